package io.github.cnl.persist;

import io.github.cnl.core.LearnerState;
import java.io.BufferedInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Objects;

/**
 * Saves and loads the complete state of a learner as a learner file: pretty-printed JSON of format
 * {@value #FORMAT}, version {@value #VERSION}, described in the {@linkplain io.github.cnl.persist
 * package documentation}. A learner restored from a file continues exactly as the saved one would
 * have ({@link io.github.cnl.core.ContextLearner#fromState}).
 *
 * <pre>{@code
 * LearnerFile.write(learner.exportState(), Path.of("model.json"));
 * ContextLearner again = ContextLearner.fromState(LearnerFile.read(Path.of("model.json"), 3));
 * }</pre>
 *
 * <p>Writing is atomic: the file is written to a temporary file in the same directory, forced to the
 * device and renamed over the target, so a failure or a crash during a save leaves the previous save
 * intact. Reading refuses, with an {@link InvalidLearnerFileException} whose message names the file
 * and the problem, a file that is truncated or not JSON, that is not a learner file, that has another
 * format version, whose fields are missing, mistyped, out of range or inconsistent, or that holds a
 * learner of another number of perceptions than expected.
 *
 * <p>Needs {@code com.fasterxml.jackson.core:jackson-core}, an optional dependency of cnl; without
 * it every method throws an {@link IllegalStateException} that says so.
 */
public final class LearnerFile {

    /** The value of the {@code "format"} field of a learner file. */
    public static final String FORMAT = "cnl-learner";
    /** The format version this cnl writes and reads. */
    public static final int VERSION = 1;

    private LearnerFile() {
    }

    /**
     * Writes a learner's state, atomically replacing {@code file} if it exists.
     *
     * @param state the state, from {@link io.github.cnl.core.ContextLearner#exportState()}
     * @param file the file to write; its directory must exist
     * @throws IOException if the file cannot be written; the previous file is then unchanged
     * @throws IllegalStateException if jackson-core is not on the class path
     */
    public static void write(LearnerState state, Path file) throws IOException {
        Objects.requireNonNull(state, "state");
        Objects.requireNonNull(file, "file");
        JacksonCheck.require();
        try {
            AtomicFile.write(file, out -> LearnerJsonWriter.write(state, out));
        } catch (NoClassDefFoundError e) {
            throw JacksonCheck.missing(e);
        }
    }

    /**
     * Reads a learner's state, whatever its number of perceptions.
     *
     * @param file a learner file
     * @return the state, for {@link io.github.cnl.core.ContextLearner#fromState}
     * @throws InvalidLearnerFileException if the file is refused; {@link InvalidLearnerFileException#reason()}
     *     and the message say why
     * @throws IOException if the file cannot be read
     * @throws IllegalStateException if jackson-core is not on the class path
     */
    public static LearnerState read(Path file) throws IOException {
        Objects.requireNonNull(file, "file");
        return decode(file, 0);
    }

    /**
     * Reads a learner's state and requires a number of perceptions.
     *
     * @param file a learner file
     * @param expectedPerceptions the number of perceptions the learner must have, at least 1
     * @return the state, for {@link io.github.cnl.core.ContextLearner#fromState}
     * @throws InvalidLearnerFileException if the file is refused, in particular with
     *     {@link InvalidLearnerFileException.Reason#WRONG_PERCEPTIONS} and a message naming both
     *     numbers if the learner has another number of perceptions
     * @throws IOException if the file cannot be read
     * @throws IllegalArgumentException if {@code expectedPerceptions < 1}
     * @throws IllegalStateException if jackson-core is not on the class path
     */
    public static LearnerState read(Path file, int expectedPerceptions) throws IOException {
        Objects.requireNonNull(file, "file");
        if (expectedPerceptions < 1) {
            throw new IllegalArgumentException("expectedPerceptions must be >= 1, got " + expectedPerceptions);
        }
        return decode(file, expectedPerceptions);
    }

    private static LearnerState decode(Path file, int expectedPerceptions) throws IOException {
        JacksonCheck.require();
        try {
            return LearnerJsonDecoder.decode(readRoot(file, "a cnl learner file"), expectedPerceptions);
        } catch (NoClassDefFoundError e) {
            throw JacksonCheck.missing(e);
        }
    }

    /**
     * @param file a JSON file
     * @param kind what it should be, for the message if its root is not an object
     * @return its root object
     * @throws IOException if it cannot be read, is not JSON or its root is not an object
     */
    static JsonObject readRoot(Path file, String kind) throws IOException {
        try (InputStream in = new BufferedInputStream(Files.newInputStream(file))) {
            return JsonObject.root(JsonInput.parse(in, file.toString()), file.toString(), kind);
        }
    }
}
