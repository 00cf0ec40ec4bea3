package io.github.cnl.core.model;

import java.util.Arrays;

/**
 * The affine model {@code f(P) = a_0 + sum a_i p_i} of one output of a context agent: its
 * coefficients, its prediction, and the counts of the paper's weighted update (docs/SPECIFICATION.md §7
 * and the paper's §3.3), which {@link AffineModelUpdate} applies in place:
 *
 * <ul>
 *   <li>for {@code m} situations of weight {@code w}, {@code N_a = max(ceil(m (1 - w) / w), n + 2)}
 *       artificial situations ({@link #artificialCount});</li>
 *   <li>each real situation repeated {@code max(1, round(N_a w / (m (1 - w))))} times, so that the
 *       real situations make up the fraction {@code w} of the rows (capped at
 *       {@value #MAX_REPETITIONS} repetitions, which only matters for {@code w} close to 1;
 *       {@link #repetitions}).</li>
 * </ul>
 *
 * <p>As a {@link LocalModel} it is the model of one output (output 0), the one a learner of one
 * output gives its contexts; {@link AffineLocalModel} holds one per output. The update drawn row by
 * row and fitted by Commons Math's {@code MillerUpdatingRegression} is the tests' reference of
 * {@link AffineModelUpdate}.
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
