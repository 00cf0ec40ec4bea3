package io.github.cnl.cli;

import io.github.cnl.experiment.TextTable;
import io.github.cnl.tasks.table.OutputErrors;
import io.github.cnl.tasks.table.ScoreReport;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * The score table that {@code cnl score} and {@code cnl learn --test-fraction} print: one line per
 * output and predictor ({@value #MODEL}, then, when the model's training rows are known,
 * {@value #MEAN} and {@value #NEAREST}), with its RMSE, MAE and R² ({@code -} for an output
 * constant over the rows scored), numbers to 6 significant digits.
 */
final class ScoreText {

    /** The model's line. */
    static final String MODEL = "cnl";
    /** The line of predicting the training rows' mean. */
    static final String MEAN = "training mean";
    /** The line of the nearest training row. */
    static final String NEAREST = "1-NN";

    private ScoreText() {
    }

    /**
     * @param report the scores
     * @return the table, lines ending with a line break
     */
    static String table(ScoreReport report) {
        TextTable table = new TextTable(List.of("output", "predictor", "RMSE", "MAE", "R2"));
        List<String> outputs = report.model().outputs();
        for (int k = 0; k < outputs.size(); k++) {
            add(table, outputs.get(k), MODEL, report.model(), k);
            if (report.trainingMean().isPresent()) {
                add(table, outputs.get(k), MEAN, report.trainingMean().get(), k);
                add(table, outputs.get(k), NEAREST, report.nearestNeighbor().get(), k);
            }
        }
        return table.render();
    }

    private static void add(TextTable table, String output, String predictor, OutputErrors errors, int k) {
        List<String> row = new ArrayList<>(List.of(output, predictor));
        row.add(number(errors.rootMeanSquareError()[k]));
        row.add(number(errors.meanAbsoluteError()[k]));
        double r2 = errors.rSquared()[k];
        row.add(Double.isNaN(r2) ? "-" : String.format(Locale.ROOT, "%.4f", r2));
        table.add(row);
    }

    private static String number(double v) {
        return String.format(Locale.ROOT, "%.6g", v);
    }
}
