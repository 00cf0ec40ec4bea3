package io.github.cnl.cli;

import io.github.cnl.experiment.FileErrors;
import io.github.cnl.persist.InvalidLearnerFileException;
import io.github.cnl.tasks.table.TableModel;
import io.github.cnl.tasks.table.TableModelFile;
import java.io.IOException;
import java.nio.file.Path;
import picocli.CommandLine.Model.CommandSpec;

/** Reads the table model a command names, refusing it on one line. */
final class TableModels {

    private TableModels() {
    }

    /**
     * @param spec the command
     * @param option the option naming the file, for messages
     * @param file the model file
     * @return the model
     * @throws CsvOptions.Refused if the file is missing, unreadable, refused, not of a table, or of
     *     a learner that has learnt nothing
     */
    static TableModel read(CommandSpec spec, String option, Path file) {
        TableModel model;
        try {
            model = TableModelFile.read(file);
        } catch (InvalidLearnerFileException e) {
            throw new CsvOptions.Refused(e.getMessage());
        } catch (IOException e) {
            throw new CsvOptions.Refused(FileErrors.unreadable(option, file, e));
        } catch (IllegalStateException e) {
            throw new CsvOptions.Refused(e.getMessage());
        }
        if (model.learner().snapshot().size() == 0) {
            throw new CsvOptions.Refused(file + " holds a learner that has learnt nothing yet");
        }
        return model;
    }
}
