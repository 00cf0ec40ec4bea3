package io.github.cnl.core.model;

import java.util.random.RandomGenerator;

/**
 * The design rows of one weighted update (ALGORITHM.md §6): {@code N_a} artificial perception
 * vectors drawn around the centre of the validity box, then each real situation's perceptions
 * repeated so that the real situations make up the fraction {@code w} of the rows. The rows are the
 * same for every output of a context; only their labels differ ({@link #label}).
 */
final class WeightedRows {

    private final double[][] rows;
    private final int artificial;
    private final int count;
    private final int repetitions;

    private WeightedRows(double[][] rows, int artificial, int count, int repetitions) {
        this.rows = rows;
        this.artificial = artificial;
        this.count = count;
        this.repetitions = repetitions;
    }

    /**
     * Draws the artificial vectors, in order, each coordinate from a normal law centred on the
     * range centre with standard deviation {@code sqrt((end_i - start_i) / 10)}, and appends the
     * real perception vectors, each repeated (referenced, not copied).
     *
     * @param xs the real perception vectors (not modified)
     * @param count how many of them to use
     * @param weight their weight
     * @param start starts of the validity ranges (not modified)
     * @param end ends of the validity ranges (not modified)
     * @param random the generator of the artificial vectors
     * @return the rows
     */
    static WeightedRows draw(double[][] xs, int count, double weight, double[] start, double[] end,
            RandomGenerator random) {
        int n = start.length;
        int artificial = MillerLocalModel.artificialCount(count, weight, n);
        int repetitions = MillerLocalModel.repetitions(artificial, count, weight);
        double[] centre = new double[n];
        double[] sd = new double[n];
        for (int i = 0; i < n; i++) {
            centre[i] = (start[i] + end[i]) / 2;
            sd[i] = Math.sqrt((end[i] - start[i]) / 10);
        }
        double[][] rows = new double[artificial + count * repetitions][];
        int row = 0;
        for (int k = 0; k < artificial; k++) {
            double[] x = new double[n];
            for (int i = 0; i < n; i++) {
                x[i] = centre[i] + sd[i] * random.nextGaussian();
            }
            rows[row++] = x;
        }
        for (int s = 0; s < count; s++) {
            for (int r = 0; r < repetitions; r++) {
                rows[row++] = xs[s];
            }
        }
        return new WeightedRows(rows, artificial, count, repetitions);
    }

    /** @return the rows: the artificial vectors first, then the real ones repeated (not to be modified) */
    double[][] rows() {
        return rows;
    }

    /**
     * The labels of the rows for one output: the artificial vectors labelled by that output's
     * current model, the real ones by their own values.
     *
     * @param model the output's model before the update
     * @param ys the real situations' values for this output (not modified)
     * @return one label per row
     */
    double[] label(MillerLocalModel model, double[] ys) {
        double[] labels = labelArtificial(model);
        int row = artificial;
        for (int s = 0; s < count; s++) {
            for (int r = 0; r < repetitions; r++) {
                labels[row++] = ys[s];
            }
        }
        return labels;
    }

    /**
     * The labels of the rows for output {@code output} of situations given one array of outputs
     * each.
     *
     * @param model the output's model before the update
     * @param ys the real situations' outputs, {@code ys[s][output]} (not modified)
     * @param output the output
     * @return one label per row
     */
    double[] label(MillerLocalModel model, double[][] ys, int output) {
        double[] labels = labelArtificial(model);
        int row = artificial;
        for (int s = 0; s < count; s++) {
            double y = ys[s][output];
            for (int r = 0; r < repetitions; r++) {
                labels[row++] = y;
            }
        }
        return labels;
    }

    private double[] labelArtificial(MillerLocalModel model) {
        double[] labels = new double[rows.length];
        for (int k = 0; k < artificial; k++) {
            labels[k] = model.predict(rows[k]);
        }
        return labels;
    }
}
