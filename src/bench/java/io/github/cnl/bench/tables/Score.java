package io.github.cnl.bench.tables;

/**
 * The benchmark's score: for each output, the held-out RMSE divided by the RMSE of predicting the
 * training rows' mean of that output on the same held-out rows; the table's score is the worst
 * output's (lower is better; 1 is no better than the mean).
 */
public final class Score {

    private Score() {
    }

    /**
     * @param table the table (its training means and held-out truth)
     * @param predictions one row of m predictions per held-out row
     * @return the worst output's ratio
     */
    public static double worst(BenchTable table, double[][] predictions) {
        double[] ratios = perOutput(table, predictions);
        double worst = 0;
        for (double r : ratios) {
            worst = Math.max(worst, r);
        }
        return worst;
    }

    /**
     * @param table the table
     * @param predictions one row of m predictions per held-out row
     * @return each output's ratio
     */
    public static double[] perOutput(BenchTable table, double[][] predictions) {
        int m = table.m();
        double[][] train = table.trainOutputs();
        double[][] truth = table.testOutputs();
        double[] ratios = new double[m];
        for (int k = 0; k < m; k++) {
            double mean = 0;
            for (double[] row : train) {
                mean += row[k] / train.length;
            }
            double err = 0;
            double base = 0;
            for (int r = 0; r < truth.length; r++) {
                double e = predictions[r][k] - truth[r][k];
                double b = mean - truth[r][k];
                err += e * e;
                base += b * b;
            }
            ratios[k] = Math.sqrt(err / base);
        }
        return ratios;
    }
}
