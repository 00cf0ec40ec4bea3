package io.github.cnl.core.model;

import java.util.random.RandomGenerator;
import org.apache.commons.math3.stat.regression.MillerUpdatingRegression;

/**
 * The paper's weighted update of a local model as first written, kept as the tests' reference of
 * {@link AffineModelUpdate} (docs/SPECIFICATION.md §7): the artificial situations and the repeated
 * real ones drawn as rows ({@link WeightedRows}), then fitted with intercept by Commons Math's
 * {@link MillerUpdatingRegression} (Miller's AS 274). A fit that Commons Math refuses, or whose
 * estimates are not all finite, keeps the previous coefficients; the update never throws.
 */
final class ReferenceUpdate {

    private ReferenceUpdate() {
    }

    /**
     * Learns the first {@code count} situations {@code (xs[k], ys[k])} into one output's model so
     * that they make up the fraction {@code weight} of the fit, the rest being artificial situations
     * drawn around the centre of the validity box {@code [start, end]} and labelled by the current
     * model.
     *
     * @param model the model, updated in place
     * @param xs perception vectors (not modified)
     * @param ys their outputs (not modified)
     * @param count number of situations to use, at least 1
     * @param weight their weight, in (0, 1]
     * @param start starts of the validity ranges (not modified)
     * @param end ends of the validity ranges (not modified)
     * @param random the generator the artificial situations are drawn from
     * @return {@code true} if the fit succeeded, {@code false} if it failed and the model is unchanged
     */
    static boolean update(MillerLocalModel model, double[][] xs, double[] ys, int count, double weight,
            double[] start, double[] end, RandomGenerator random) {
        int artificial = MillerLocalModel.artificialCount(count, weight, model.dimension());
        int repetitions = MillerLocalModel.repetitions(artificial, count, weight);
        double[][] rows = WeightedRows.draw(xs, count, artificial, repetitions, start, end, random);
        return fit(model, rows, WeightedRows.label(rows, artificial, count, repetitions, model, ys));
    }

    /**
     * The same update of every output of a model, on one draw of artificial situations shared by
     * the outputs, each labelled by its own output's current function.
     *
     * @param model a {@link MillerLocalModel} (one output) or an {@link AffineLocalModel}, updated in place
     * @param xs perception vectors (not modified)
     * @param ys their outputs, {@code ys[s][k]} for output k (not modified)
     * @param count number of situations to use, at least 1
     * @param weight their weight, in (0, 1]
     * @param start starts of the validity ranges (not modified)
     * @param end ends of the validity ranges (not modified)
     * @param random the generator the artificial situations are drawn from
     * @return the number of outputs whose fit failed and which kept their previous function
     */
    static int update(LocalModel model, double[][] xs, double[][] ys, int count, double weight, double[] start,
            double[] end, RandomGenerator random) {
        int artificial = MillerLocalModel.artificialCount(count, weight, model.dimension());
        int repetitions = MillerLocalModel.repetitions(artificial, count, weight);
        double[][] rows = WeightedRows.draw(xs, count, artificial, repetitions, start, end, random);
        int failed = 0;
        for (int k = 0; k < model.outputs(); k++) {
            MillerLocalModel output = model instanceof AffineLocalModel affine ? affine.output(k)
                    : (MillerLocalModel) model;
            if (!fit(output, rows, WeightedRows.label(rows, artificial, count, repetitions, output, ys, k))) {
                failed++;
            }
        }
        return failed;
    }

    /**
     * Replaces the model's coefficients by the least-squares fit, with intercept, of the rows.
     *
     * @return {@code true} if the fit succeeded, {@code false} if Commons Math refused it or gave a
     *     non-finite estimate, and the model is unchanged
     */
    private static boolean fit(MillerLocalModel model, double[][] rows, double[] labels) {
        MillerUpdatingRegression regression = new MillerUpdatingRegression(model.dimension(), true);
        double[] estimates;
        try {
            regression.addObservations(rows, labels);
            estimates = regression.regress().getParameterEstimates();
        } catch (RuntimeException refused) {
            return false;
        }
        double[] coefficients = model.coefficientsView();
        if (estimates.length != coefficients.length) {
            return false;
        }
        for (double a : estimates) {
            if (!Double.isFinite(a)) {
                return false;
            }
        }
        System.arraycopy(estimates, 0, coefficients, 0, coefficients.length);
        return true;
    }
}
