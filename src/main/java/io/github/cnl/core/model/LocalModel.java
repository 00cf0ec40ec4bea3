package io.github.cnl.core.model;

import java.util.random.RandomGenerator;

/**
 * The local model of a context agent: predicts the output from a perception vector and learns a set
 * of situations with a weight. Implementations never throw from {@link #update}: a fit that fails
 * keeps the previous model and says so by returning {@code false}.
 */
public interface LocalModel {

    /** @return the number of perceptions */
    int dimension();

    /**
     * @param perceptions a perception vector of {@link #dimension()} values (not modified)
     * @return the prediction
     */
    double predict(double[] perceptions);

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
    boolean update(double[][] xs, double[] ys, int count, double weight, double[] start, double[] end,
            RandomGenerator random);

    /** @return a copy of the coefficients {@code a_0, a_1, ..., a_n} */
    double[] coefficients();
}
