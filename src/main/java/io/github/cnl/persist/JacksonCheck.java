package io.github.cnl.persist;

/**
 * Turns the absence of jackson-core, an optional dependency of cnl, into a clear error. Only the
 * package-private JSON classes refer to Jackson, so the public entry points load without it and
 * catch the {@link NoClassDefFoundError} that the first use of those classes raises.
 */
final class JacksonCheck {

    /** The artifact a library user adds to save and load learners. */
    static final String ARTIFACT = "com.fasterxml.jackson.core:jackson-core";

    private JacksonCheck() {
    }

    /**
     * @param e the error raised by the missing classes
     * @return the exception to throw instead, naming the artifact to add
     */
    static IllegalStateException missing(NoClassDefFoundError e) {
        return new IllegalStateException("saving and loading learners needs " + ARTIFACT
                + " (2.x) on the class path, an optional dependency of cnl: add it to your build (missing class: "
                + e.getMessage() + ")", e);
    }
}
