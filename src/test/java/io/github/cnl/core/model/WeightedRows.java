package io.github.cnl.core.model;

import java.util.random.RandomGenerator;

/**
 * The design rows of one weighted update (docs/SPECIFICATION.md §7): {@code N_a} artificial
 * perception vectors drawn around the centre of the validity box, then each real situation's
 * perceptions repeated so that the real situations make up the fraction {@code w} of the rows. The
 * rows are the same for every output of a context; only their labels differ ({@link #label}).
 * Static, so that an update allocates nothing beyond its rows and labels.
 */
final class WeightedRows {

    private WeightedRows() {
    }

    /**
     * Draws the artificial vectors, in order, each coordinate from a normal law centred on the
     * range centre with standard deviation {@code sqrt((end_i - start_i) / 10)}, and appends the
     * real perception vectors, each repeated (referenced, not copied).
     *
     * @param xs the real perception vectors (not modified)
     * @param count how many of them to use
     * @param artificial the number of artificial vectors, {@link MillerLocalModel#artificialCount}
     * @param repetitions the repetitions of each real vector, {@link MillerLocalModel#repetitions}
     * @param start starts of the validity ranges (not modified)
     * @param end ends of the validity ranges (not modified)
     * @param random the generator of the artificial vectors
     * @return the rows: the artificial vectors first, then the real ones repeated
     */
    static double[][] draw(double[][] xs, int count, int artificial, int repetitions, double[] start, double[] end,
            RandomGenerator random) {
        int n = start.length;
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
        return rows;
    }

    /**
     * The labels of the rows for one output: the artificial vectors labelled by that output's
     * current model, the real ones by their own values {@code ys[s][output]}.
     *
     * @param rows the rows of {@link #draw} (not modified)
     * @param artificial the number of artificial vectors at their head
     * @param count the number of real situations
     * @param repetitions the repetitions of each real situation
     * @param model the output's model before the update
     * @param ys the real situations' outputs (not modified)
     * @param output the output
     * @return one label per row
     */
    static double[] label(double[][] rows, int artificial, int count, int repetitions, MillerLocalModel model,
            double[][] ys, int output) {
        double[] labels = new double[rows.length];
        for (int k = 0; k < artificial; k++) {
            labels[k] = model.predict(rows[k]);
        }
        int row = artificial;
        for (int s = 0; s < count; s++) {
            double y = ys[s][output];
            for (int r = 0; r < repetitions; r++) {
                labels[row++] = y;
            }
        }
        return labels;
    }

    /**
     * {@link #label(double[][], int, int, int, MillerLocalModel, double[][], int)} for situations
     * of one output given as one value each.
     *
     * @param rows the rows of {@link #draw} (not modified)
     * @param artificial the number of artificial vectors at their head
     * @param count the number of real situations
     * @param repetitions the repetitions of each real situation
     * @param model the model before the update
     * @param ys the real situations' values (not modified)
     * @return one label per row
     */
    static double[] label(double[][] rows, int artificial, int count, int repetitions, MillerLocalModel model,
            double[] ys) {
        double[] labels = new double[rows.length];
        for (int k = 0; k < artificial; k++) {
            labels[k] = model.predict(rows[k]);
        }
        int row = artificial;
        for (int s = 0; s < count; s++) {
            for (int r = 0; r < repetitions; r++) {
                labels[row++] = ys[s];
            }
        }
        return labels;
    }
}
