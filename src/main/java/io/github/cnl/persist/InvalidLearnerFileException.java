package io.github.cnl.persist;

import java.io.IOException;
import java.util.Objects;

/**
 * A file that {@link LearnerFile} or {@link io.github.cnl.tasks.arm.ArmModelFile} refuses to read. The message names the file
 * and says what is wrong with it; {@link #reason()} says the same for programs.
 */
public final class InvalidLearnerFileException extends IOException {

    private static final long serialVersionUID = 1L;

    /** Why a file is refused. */
    public enum Reason {
        /** The file is empty, truncated or not JSON at all. */
        NOT_JSON,
        /** The file is JSON but its {@code "format"} is missing or names another kind of file. */
        NOT_A_CNL_FILE,
        /** The file has a format version this cnl does not read. */
        UNSUPPORTED_VERSION,
        /** A field is missing, has the wrong type or a value out of range, or the parts disagree. */
        CORRUPTED,
        /** The content does not match the checksum the file carries: it was changed after the save. */
        CHECKSUM_MISMATCH,
        /** The learner has another number of perceptions than the caller expects. */
        WRONG_PERCEPTIONS,
        /**
         * The file describes no task (a learner alone) or another kind of task than the caller
         * expects, such as a model of a table given where an arm model is needed.
         */
        WRONG_TASK,
        /**
         * The file holds another kind of content than the caller reads ({@link LearnerFile.Contents#kind()}),
         * such as a saved reacher given where a learner is needed.
         */
        WRONG_KIND
    }

    /** Why the file is refused. */
    private final Reason reason;

    /**
     * A refusal of a learner file.
     *
     * @param reason why the file is refused
     * @param message what is wrong, naming the file
     * @param cause the underlying error, or {@code null}
     */
    public InvalidLearnerFileException(Reason reason, String message, Throwable cause) {
        super(message, cause);
        this.reason = Objects.requireNonNull(reason, "reason");
    }

    /** {@return why the file is refused} */
    public Reason reason() {
        return reason;
    }
}
