package io.github.cnl.core.model;

import java.util.Arrays;
import java.util.random.RandomGenerator;
import org.apache.commons.math3.stat.regression.MillerUpdatingRegression;

/**
 * The affine model {@code f(P) = a_0 + sum a_i p_i} of one output of a context agent, updated with a weight
 * by least squares with Miller's AS 274 algorithm (A. J. Miller, "Algorithm AS 274: Least squares
 * routines to supplement those of Gentleman", JRSS C 41(2), 1992), through Commons Math's
 * {@link MillerUpdatingRegression}, as docs/SPECIFICATION.md §7 and the paper's §3.3 describe:
 *
 * <ul>
 *   <li>for {@code m} situations of weight {@code w}, {@code N_a = max(ceil(m (1 - w) / w), n + 2)}
 *       artificial situations are drawn, each coordinate from a normal law centred on the range
 *       centre with standard deviation {@code sqrt((end_i - start_i) / 10)}, and labelled by the
 *       current model;</li>
 *   <li>each real situation is repeated {@code max(1, round(N_a w / (m (1 - w))))} times, so that
 *       the real situations make up the fraction {@code w} of the rows (capped at
 *       {@value #MAX_REPETITIONS} repetitions, which only matters for {@code w} close to 1);</li>
 *   <li>the new coefficients are the least-squares fit, with intercept, of all those rows.</li>
 * </ul>
 *
 * A fit that Commons Math refuses, or whose estimates are not all finite, keeps the previous
 * coefficients: {@link #update} returns {@code false} and never throws.
 *
 * <p>As a {@link LocalModel} it is the model of one output (output 0), the one a learner of one
 * output gives its contexts; {@link AffineLocalModel} holds one per output.
 */
final class MillerLocalModel implements LocalModel {

    /** Upper bound on the repetitions of one real situation. */
    public static final int MAX_REPETITIONS = 1000;

    private final double[] coefficients;

    /**
     * @param coefficients {@code a_0, ..., a_n}, all finite (copied)
     */
    public MillerLocalModel(double[] coefficients) {
        if (coefficients.length < 2) {
            throw new IllegalArgumentException("coefficients must hold a_0 and at least one slope, got "
                    + coefficients.length);
        }
        for (int i = 0; i < coefficients.length; i++) {
            if (!Double.isFinite(coefficients[i])) {
                throw new IllegalArgumentException("coefficient " + i + " must be finite, got " + coefficients[i]);
            }
        }
        this.coefficients = coefficients.clone();
    }

    /**
     * @param dimension the number of perceptions n &ge; 1
     * @param value the constant value
     * @return the model {@code f(P) = value}
     */
    public static MillerLocalModel constant(int dimension, double value) {
        double[] a = new double[dimension + 1];
        a[0] = value;
        return new MillerLocalModel(a);
    }

    @Override
    public int dimension() {
        return coefficients.length - 1;
    }

    /**
     * @param perceptions a perception vector of {@link #dimension()} values (not modified)
     * @return the prediction {@code a_0 + sum a_i p_i}
     */
    public double predict(double[] perceptions) {
        double y = coefficients[0];
        for (int i = 1; i < coefficients.length; i++) {
            y += coefficients[i] * perceptions[i - 1];
        }
        return y;
    }

    /** @return 1: this is the model of one output */
    @Override
    public int outputs() {
        return 1;
    }

    /**
     * @param output 0, the only output
     * @param perceptions a perception vector of {@link #dimension()} values (not modified)
     * @return the prediction {@code a_0 + sum a_i p_i}
     * @throws IllegalArgumentException if {@code output} is not 0
     */
    @Override
    public double predict(int output, double[] perceptions) {
        checkOutput(output);
        return predict(perceptions);
    }

    @Override
    public void predictAll(double[] perceptions, double[] predictions) {
        predictions[0] = predict(perceptions);
    }

    /**
     * @param output 0, the only output
     * @return {@link #slopeNorm()}
     * @throws IllegalArgumentException if {@code output} is not 0
     */
    @Override
    public double slopeNorm(int output) {
        checkOutput(output);
        return slopeNorm();
    }

    /**
     * @param output 0, the only output
     * @return {@link #coefficients()}
     * @throws IllegalArgumentException if {@code output} is not 0
     */
    @Override
    public double[] coefficients(int output) {
        checkOutput(output);
        return coefficients();
    }

    private static void checkOutput(int output) {
        if (output != 0) {
            throw new IllegalArgumentException("output must be 0 for a model of one output, got " + output);
        }
    }

    /**
     * @return {@code sqrt(1 + sum a_i^2)}, the factor between the vertical and the orthogonal
     *     distance of a point to the model's hyperplane
     */
    public double slopeNorm() {
        double s = 1;
        for (int i = 1; i < coefficients.length; i++) {
            s += coefficients[i] * coefficients[i];
        }
        return Math.sqrt(s);
    }

    /**
     * The number of artificial situations for {@code m} real ones of weight {@code w}.
     *
     * @param m real situations
     * @param w their weight
     * @param n number of perceptions
     * @return {@code max(ceil(m (1 - w) / w), n + 2)}; the ceiling forgives rounding noise of 1e-9
     */
    public static int artificialCount(int m, double w, int n) {
        double exact = m * (1 - w) / w;
        long ceil = (long) Math.ceil(exact - 1e-9);
        return (int) Math.max(Math.min(ceil, Integer.MAX_VALUE / 2), n + 2L);
    }

    /**
     * The repetitions of each real situation.
     *
     * @param artificial the number of artificial situations
     * @param m real situations
     * @param w their weight
     * @return {@code max(1, round(N_a w / (m (1 - w))))}, at most {@value #MAX_REPETITIONS}
     */
    public static int repetitions(int artificial, int m, double w) {
        if (w >= 1) {
            return MAX_REPETITIONS;
        }
        double exact = artificial * w / (m * (1 - w));
        return (int) Math.max(1, Math.min(MAX_REPETITIONS, Math.round(exact)));
    }

    /**
     * Learns the first {@code count} situations {@code (xs[k], ys[k])} so that they make up the
     * fraction {@code weight} of the fit, the rest being artificial situations drawn around the
     * centre of the validity box {@code [start, end]} and labelled by the current model.
     *
     * @param xs perception vectors (not modified)
     * @param ys their outputs (not modified)
     * @param count number of situations to use, at least 1
     * @param weight their weight, in (0, 1]
     * @param start starts of the validity ranges (not modified)
     * @param end ends of the validity ranges (not modified)
     * @param random the generator the artificial situations are drawn from
     * @return {@code true} if the fit succeeded, {@code false} if it failed and the model is unchanged
     */
    public boolean update(double[][] xs, double[] ys, int count, double weight, double[] start, double[] end,
            RandomGenerator random) {
        int artificial = artificialCount(count, weight, dimension());
        int repetitions = repetitions(artificial, count, weight);
        double[][] rows = WeightedRows.draw(xs, count, artificial, repetitions, start, end, random);
        return fit(rows, WeightedRows.label(rows, artificial, count, repetitions, this, ys));
    }

    /**
     * {@link LocalModel#update} of one output: {@link #update(double[][], double[], int, double,
     * double[], double[], RandomGenerator)} with the values {@code ys[s][0]}.
     *
     * @param xs perception vectors (not modified)
     * @param ys their outputs, {@code ys[s][0]} (not modified)
     * @param count number of situations to use, at least 1
     * @param weight their weight, in (0, 1]
     * @param start starts of the validity ranges (not modified)
     * @param end ends of the validity ranges (not modified)
     * @param random the generator the artificial situations are drawn from
     * @return 0 if the fit succeeded, 1 if it failed and the model is unchanged
     */
    @Override
    public int update(double[][] xs, double[][] ys, int count, double weight, double[] start, double[] end,
            RandomGenerator random) {
        int artificial = artificialCount(count, weight, dimension());
        int repetitions = repetitions(artificial, count, weight);
        double[][] rows = WeightedRows.draw(xs, count, artificial, repetitions, start, end, random);
        return fit(rows, WeightedRows.label(rows, artificial, count, repetitions, this, ys, 0)) ? 0 : 1;
    }

    /**
     * Replaces the coefficients by the least-squares fit, with intercept, of the given rows.
     *
     * @param rows the perception vectors (not modified)
     * @param labels their labels (not modified)
     * @return {@code true} if the fit succeeded, {@code false} if Commons Math refused it or gave a
     *     non-finite estimate, and the model is unchanged
     */
    boolean fit(double[][] rows, double[] labels) {
        // All rows in one addObservations call: the same rows in the same order as one
        // addObservation each, but the JIT compiles commons-math's loop as one hot method (measured:
        // two to two and a half times faster, and steadier between runs).
        MillerUpdatingRegression regression = new MillerUpdatingRegression(dimension(), true);
        double[] estimates;
        try {
            regression.addObservations(rows, labels);
            estimates = regression.regress().getParameterEstimates();
        } catch (RuntimeException refused) {
            return false;
        }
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

    /** The coefficients themselves, for {@link AffineModelUpdate}, which updates them in place. */
    double[] coefficientsView() {
        return coefficients;
    }

    /** @return a copy of the coefficients {@code a_0, a_1, ..., a_n} */
    public double[] coefficients() {
        return coefficients.clone();
    }

    /**
     * @param i a coefficient index, 0 for the intercept
     * @return coefficient {@code a_i}
     */
    public double coefficient(int i) {
        return coefficients[i];
    }

    /** @return a new model with the same coefficients */
    @Override
    public MillerLocalModel copy() {
        return new MillerLocalModel(coefficients);
    }

    @Override
    public String toString() {
        return "MillerLocalModel" + Arrays.toString(coefficients);
    }
}
