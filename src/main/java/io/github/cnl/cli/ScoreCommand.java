package io.github.cnl.cli;

import io.github.cnl.core.AnswerMode;
import io.github.cnl.tasks.DescriptionReader;
import io.github.cnl.tasks.table.DataTable;
import io.github.cnl.tasks.table.ScoreReport;
import io.github.cnl.tasks.table.TableModel;
import io.github.cnl.tasks.table.TableModelFile;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * {@code cnl score --model MODEL.json --data TEST.csv}: how well a table model predicts the rows of
 * a CSV holding its input and output columns: per output RMSE, MAE and R² ({@link ScoreText}),
 * beside predicting the mean of the model's training rows and their nearest row (1-NN) when the
 * model keeps them ({@code learn --keep-rows}); otherwise it says that it holds none. The numbers
 * are {@link TableModel#score}'s. Writes no file.
 */
@Command(name = "score", mixinStandardHelpOptions = true, sortOptions = false,
        header = "Score a table model on a CSV with the true outputs.",
        description = "Prints per output the RMSE, MAE and R2 of a model saved by 'cnl learn' on the rows of a CSV"
                + " holding its input and output columns, beside the training mean and the nearest training row"
                + " (1-NN) when the model keeps its training rows ('cnl learn --keep-rows').")
final class ScoreCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Option(names = "--model", required = true, paramLabel = "MODEL.json", description = "A model saved by 'cnl learn'.")
    Path model;

    @Option(names = "--data", required = true, paramLabel = "TEST.csv",
            description = "Rows with the model's input and output columns (other columns are ignored).")
    Path data;

    @Option(names = "--answer", paramLabel = "paper|pooled",
            description = "How the model answers: the best context (paper) or the nearest contexts pooled (pooled);"
                    + " default: the model's own.")
    AnswerMode answer;

    @Mixin
    CsvOptions csv = new CsvOptions();

    /** For picocli. */
    ScoreCommand() {
    }

    /** @return 0 once printed, 2 if the model or the data is refused (one line on standard error) */
    @Override
    public Integer call() {
        TableModel tableModel;
        DataTable rows;
        try {
            tableModel = TableModels.read(spec, "--model", model);
            rows = tableModel.columns().numbersOf(csv.read(spec, "--data", data), true);
        } catch (CsvOptions.Refused | IllegalArgumentException e) {
            return UserFiles.refuse(spec, e.getMessage());
        }
        AnswerMode mode = answer == null ? tableModel.learner().config().answer() : answer;
        ScoreReport report = tableModel.score(rows, mode);
        PrintWriter out = spec.commandLine().getOut();
        out.println("scored " + model + " (answer " + DescriptionReader.name(mode) + ") on the " + rows.rowCount()
                + " rows of " + data + ":");
        out.print(ScoreText.table(report));
        if (report.trainingMean().isEmpty()) {
            out.println("no baselines: " + model + " holds no training rows (" + TableModelFile.TRAINING_ROWS
                    + " table); learn with --keep-rows to set it beside the training mean and 1-NN");
        } else {
            out.println("baselines from the " + tableModel.trainingRows().get().rowCount() + " training rows the model"
                    + " keeps; 1-NN on inputs standardised over them");
        }
        out.flush();
        return 0;
    }
}
