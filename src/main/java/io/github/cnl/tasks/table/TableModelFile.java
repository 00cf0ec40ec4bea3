package io.github.cnl.tasks.table;

import io.github.cnl.core.ContextLearner;
import io.github.cnl.persist.InvalidLearnerFileException;
import io.github.cnl.persist.InvalidLearnerFileException.Reason;
import io.github.cnl.persist.LearnerFile;
import io.github.cnl.tasks.TaskDescription;
import java.io.IOException;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;

/**
 * Saves and loads a {@link TableModel} as ONE learner file (version 2): the learner, in the file's
 * {@code task} entries the table task's description ({@code task=table}, its input and output
 * columns, its row order) and, when the model keeps its training rows, the table
 * {@value #TRAINING_ROWS} among the file's {@code tables}, of the input columns then the output
 * columns.
 */
public final class TableModelFile {

    /** The name of the table of training rows in a model file. */
    public static final String TRAINING_ROWS = "training";

    private TableModelFile() {
    }

    /**
     * Saves a model, atomically, as one file.
     *
     * @param file the file to write; its directory must exist
     * @param model the learner, its columns and its training rows if kept
     * @throws IOException if the file cannot be written; a previous file is then unchanged
     */
    public static void write(Path file, TableModel model) throws IOException {
        Objects.requireNonNull(file, "file");
        LearnerFile.write(contents(model), file);
    }

    /**
     * {@return what its file holds}
     *
     * @param model a table model
     */
    public static LearnerFile.Contents contents(TableModel model) {
        Objects.requireNonNull(model, "model");
        Map<String, LearnerFile.Table> tables = model.trainingRows().map(rows -> Map.of(TRAINING_ROWS,
                new LearnerFile.Table(rows.columns(), rows.rows().toArray(new double[0][])))).orElse(Map.of());
        return new LearnerFile.Contents(model.learner().exportState(), model.task().description().entries(), Map.of(),
                tables);
    }

    /**
     * Loads a model saved by {@link #write}.
     *
     * @param file the model file
     * @return the restored learner, which continues exactly as the saved one would have, its
     *     columns and its training rows if kept
     * @throws InvalidLearnerFileException if the file is refused, as {@link #of} refuses it
     * @throws java.nio.file.NoSuchFileException if the file does not exist
     * @throws IOException if the file cannot be read
     */
    public static TableModel read(Path file) throws IOException {
        Objects.requireNonNull(file, "file");
        return of(file, LearnerFile.readContents(file));
    }

    /**
     * The table model a learner file's contents hold.
     *
     * @param file the file the contents were read from, for messages
     * @param contents what it holds
     * @return the learner, its columns and its training rows if kept
     * @throws InvalidLearnerFileException with {@link Reason#WRONG_KIND} if the file holds no
     *     learner but another kind of content (a saved reacher), {@link Reason#WRONG_TASK} if the
     *     contents describe no table task, or {@link Reason#CORRUPTED} if the description, the learner or the training
     *     rows are malformed or do not fit
     */
    public static TableModel of(Path file, LearnerFile.Contents contents) throws InvalidLearnerFileException {
        Objects.requireNonNull(file, "file");
        Objects.requireNonNull(contents, "contents");
        contents.requireKind(file, LearnerFile.LEARNER, "a table model");
        if (contents.task().isEmpty()) {
            throw new InvalidLearnerFileException(Reason.WRONG_TASK, file + " holds a learner but no task"
                    + " description, so not the columns it learnt; save the model with 'cnl learn --save-model'"
                    + " or TableModelFile.write", null);
        }
        TableTask task;
        try {
            TaskDescription description = new TaskDescription(contents.task());
            if (!TableTask.TABLE.equals(description.task())) {
                throw new InvalidLearnerFileException(Reason.WRONG_TASK, file + " is a model of task \""
                        + description.task() + "\", not of a table", null);
            }
            task = TableTask.fromDescription(description);
        } catch (IllegalArgumentException e) {
            throw new InvalidLearnerFileException(Reason.CORRUPTED, file + " has a malformed table model: "
                    + e.getMessage(), e);
        }
        try {
            Optional<DataTable> rows = Optional.ofNullable(contents.tables().get(TRAINING_ROWS))
                    .map(t -> DataTable.of(file + " " + TRAINING_ROWS, t.columns(), Arrays.asList(t.rows())));
            return new TableModel(ContextLearner.fromState(contents.learner()), task, rows);
        } catch (IllegalArgumentException e) {
            throw new InvalidLearnerFileException(Reason.CORRUPTED, file + " is corrupted: " + e.getMessage(), e);
        }
    }
}
