package io.github.cnl.reach;

import io.github.cnl.persist.InvalidLearnerFileException;
import io.github.cnl.persist.InvalidLearnerFileException.Reason;
import io.github.cnl.persist.LearnerFile;
import io.github.cnl.tasks.LearningTask;
import io.github.cnl.tasks.TaskDescription;
import io.github.cnl.tasks.catalog.TaskCatalog;
import java.io.IOException;
import java.nio.file.Path;
import java.util.Objects;

/**
 * Saves and loads a {@link ReacherModel} as ONE learner file ({@link LearnerFile}, version 2) of kind
 * {@value #KIND}: the forward model's learner and the inverse learner (under {@code learners}), the
 * situations learnt and the joint limits (under {@code tables}), the task's description (under
 * {@code task}) and the reacher's settings (under {@code settings}: where the Jacobians come from,
 * the fit, the reach settings, the forward model's parameters), described in docs/SPECIFICATION.md
 * §10. A reacher loaded from its file answers bit for bit as the saved one would have, in the open and
 * in the closed loop, and goes on learning as it would have.
 *
 * <pre>{@code
 * ReacherFile.write(Path.of("reacher.json"), new ReacherModel(reacher, task));
 * ReacherModel again = ReacherFile.read(Path.of("reacher.json"));
 * double[] posture = again.reacher().openLoop().solve(goal);
 * }</pre>
 */
public final class ReacherFile {

    /** The kind of a learner file that holds a reacher. */
    public static final String KIND = "reacher";

    private ReacherFile() {
    }

    /**
     * Saves a reacher with the task it learnt, atomically, as one file.
     *
     * @param file the file to write; its directory must exist
     * @param model the reacher and its task
     * @throws IOException if the file cannot be written; a previous file is then unchanged
     */
    public static void write(Path file, ReacherModel model) throws IOException {
        Objects.requireNonNull(file, "file");
        LearnerFile.write(contents(model), file);
    }

    /**
     * {@return what its file holds}
     *
     * @param model a reacher and its task
     */
    public static LearnerFile.Contents contents(ReacherModel model) {
        Objects.requireNonNull(model, "model");
        return ReacherContents.of(model.reacher(), model.task().description().entries());
    }

    /**
     * Loads a reacher saved by {@link #write}, its task rebuilt by {@link TaskCatalog#standard()}.
     *
     * @param file the file
     * @return the reacher, which answers and learns as the saved one would have, and its task
     * @throws InvalidLearnerFileException if the file is refused, as {@link LearnerFile#readContents}
     *     and {@link #of} refuse it
     * @throws java.nio.file.NoSuchFileException if the file does not exist
     * @throws IOException if the file cannot be read
     */
    public static ReacherModel read(Path file) throws IOException {
        Objects.requireNonNull(file, "file");
        return of(file, LearnerFile.readContents(file));
    }

    /**
     * The reacher a learner file's contents hold.
     *
     * @param file the file they were read from, for messages
     * @param contents what it holds
     * @return the reacher and its task
     * @throws InvalidLearnerFileException with {@link Reason#WRONG_KIND} if the contents are of
     *     another kind than {@value #KIND} (a learner, an arm or table model), with
     *     {@link Reason#CORRUPTED} if a part is missing, unknown, out of its range or does not fit
     *     the others; the message names the file and the part
     */
    public static ReacherModel of(Path file, LearnerFile.Contents contents) throws InvalidLearnerFileException {
        Objects.requireNonNull(file, "file");
        Objects.requireNonNull(contents, "contents");
        contents.requireKind(file, KIND, "a saved reacher");
        if (contents.task().isEmpty()) {
            throw new InvalidLearnerFileException(Reason.CORRUPTED, file + " is a saved reacher without its task:"
                    + " task is missing", null);
        }
        LearningTask task;
        try {
            task = TaskCatalog.standard().create(new TaskDescription(contents.task()));
        } catch (IllegalArgumentException e) {
            throw new InvalidLearnerFileException(Reason.CORRUPTED, file + " has a malformed task description: "
                    + e.getMessage(), e);
        }
        try {
            return new ReacherModel(ReacherContents.reacher(contents), task);
        } catch (IllegalArgumentException e) {
            throw new InvalidLearnerFileException(Reason.CORRUPTED, file + " is corrupted: " + e.getMessage(), e);
        }
    }
}
