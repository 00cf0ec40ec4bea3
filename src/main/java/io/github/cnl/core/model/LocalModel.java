package io.github.cnl.core.model;


/**
 * The local model of a context agent: one affine function {@code f_k(P) = a_k,0 + sum a_k,i p_i}
 * per output {@code k} of the same perception vector, learnt from situations given a weight
 * (docs/SPECIFICATION.md §7), which {@link AffineModelUpdate} updates in place: an output whose fit
 * fails keeps its previous function.
 *
 * <p><b>Not part of the stable API</b>: public only because the learner ({@code
 * io.github.cnl.core}) builds on it; it may change in any release (README, "Stable API").
 */
public interface LocalModel {

    /** {@return the number of perceptions n} */
    int dimension();

    /** {@return the number of outputs m} */
    int outputs();

    /**
     * {@return that output's prediction}
     *
     * @param output an output index in [0, m)
     * @param perceptions a perception vector of {@link #dimension()} values (not modified)
     */
    double predict(int output, double[] perceptions);

    /**
     * Writes the prediction of every output at the given perceptions.
     *
     * @param perceptions a perception vector of {@link #dimension()} values (not modified)
     * @param predictions where to write the m predictions (modified)
     */
    void predictAll(double[] perceptions, double[] predictions);

    /**
     * {@return {@code sqrt(1 + sum a_k,i^2)} for that output, the factor between the vertical and the
     * orthogonal distance of a point to its hyperplane}
     *
     * @param output an output index in [0, m)
     */
    double slopeNorm(int output);

    /**
     * {@return a copy of that output's coefficients {@code a_k,0, a_k,1, ..., a_k,n}}
     *
     * @param output an output index in [0, m)
     */
    double[] coefficients(int output);

    /** {@return an independent model with the same coefficients} */
    LocalModel copy();

    /**
     * The model of given coefficients: a {@link MillerLocalModel} for one output, an
     * {@link AffineLocalModel} for several.
     *
     * @param coefficients one row {@code a_k,0, ..., a_k,n} per output, all of the same length &ge; 2
     *     and finite (copied)
     * @return the model
     * @throws IllegalArgumentException if there is no output, the rows differ in length, or a
     *     coefficient is not finite
     */
    static LocalModel of(double[][] coefficients) {
        return coefficients.length == 1 ? new MillerLocalModel(coefficients[0]) : AffineLocalModel.of(coefficients);
    }

    /**
     * The constant model: a {@link MillerLocalModel} for one output, an {@link AffineLocalModel} for
     * several.
     *
     * @param dimension the number of perceptions n &ge; 1
     * @param values the constant value of each output, at least one (not modified)
     * @return the model {@code f_k(P) = values[k]}
     * @throws IllegalArgumentException if there is no value or one is not finite
     */
    static LocalModel constant(int dimension, double[] values) {
        return values.length == 1 ? MillerLocalModel.constant(dimension, values[0])
                : AffineLocalModel.constant(dimension, values);
    }
}
