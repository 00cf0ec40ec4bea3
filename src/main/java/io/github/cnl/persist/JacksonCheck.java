package io.github.cnl.persist;

/**
 * Turns the absence of jackson-core, an optional dependency of cnl, into a clear error. Only the
 * package-private JSON classes refer to Jackson, so the public entry points load without it; they
 * call {@link #require()} before touching any file, and also catch the {@link NoClassDefFoundError}
 * that a use of those classes would raise.
 */
final class JacksonCheck {

    /** The artifact a library user adds to save and load learners. */
    static final String ARTIFACT = "com.fasterxml.jackson.core:jackson-core";
    /** The version cnl is built and tested with, the pom's {@code jackson.version} (a test checks it). */
    static final String VERSION = "2.22.4";

    private JacksonCheck() {
    }

    /** @throws IllegalStateException naming the artifact to add if jackson-core cannot be loaded */
    static void require() {
        try {
            Class.forName("com.fasterxml.jackson.core.JsonFactory", false, JacksonCheck.class.getClassLoader());
        } catch (ClassNotFoundException | LinkageError e) {
            NoClassDefFoundError missing = new NoClassDefFoundError(e.getMessage());
            missing.initCause(e);
            throw missing(missing);
        }
    }

    /**
     * @param e the error raised by the missing classes
     * @return the exception to throw instead, naming the artifact to add
     */
    static IllegalStateException missing(NoClassDefFoundError e) {
        return new IllegalStateException("saving and loading learners needs " + ARTIFACT + ":" + VERSION
                + " (or another 2.x) on the class path, an optional dependency of cnl: add it to your build "
                + "(missing class: " + e.getMessage() + ")", e);
    }
}
