package io.github.cnl.core.model;

import java.util.Arrays;

/**
 * The {@link LocalModel} of cnl's context agents of several outputs: one {@link MillerLocalModel} per
 * output ({@link #output}), which {@link AffineModelUpdate} updates in place, output by output on the
 * same artificial rows (a learner of one output uses a {@link MillerLocalModel} itself, see
 * {@link LocalModel#of}). Outputs fit independently: one whose fit fails keeps its previous function
 * while the others take their new one.
 */
final class AffineLocalModel implements LocalModel {

    private final MillerLocalModel[] outputs;

    private AffineLocalModel(MillerLocalModel[] outputs) {
        this.outputs = outputs;
    }

    /**
     * @param coefficients one row {@code a_k,0, ..., a_k,n} per output, all of the same length &ge; 2
     *     and finite (copied)
     * @return the model
     * @throws IllegalArgumentException if there is no output, the rows differ in length, or a
     *     coefficient is not finite
     */
    public static AffineLocalModel of(double[][] coefficients) {
        if (coefficients.length < 1) {
            throw new IllegalArgumentException("a local model needs at least one output, got 0 rows of coefficients");
        }
        MillerLocalModel[] models = new MillerLocalModel[coefficients.length];
        for (int k = 0; k < models.length; k++) {
            if (coefficients[k].length != coefficients[0].length) {
                throw new IllegalArgumentException("output " + k + " has " + coefficients[k].length
                        + " coefficients, output 0 has " + coefficients[0].length);
            }
            models[k] = new MillerLocalModel(coefficients[k]);
        }
        return new AffineLocalModel(models);
    }

    /**
     * @param dimension the number of perceptions n &ge; 1
     * @param values the constant value of each output (not modified)
     * @return the model {@code f_k(P) = values[k]}
     * @throws IllegalArgumentException if there is no value or one is not finite
     */
    public static AffineLocalModel constant(int dimension, double[] values) {
        if (values.length < 1) {
            throw new IllegalArgumentException("a local model needs at least one output, got no value");
        }
        MillerLocalModel[] models = new MillerLocalModel[values.length];
        for (int k = 0; k < models.length; k++) {
            models[k] = MillerLocalModel.constant(dimension, values[k]);
        }
        return new AffineLocalModel(models);
    }

    @Override
    public int dimension() {
        return outputs[0].dimension();
    }

    @Override
    public int outputs() {
        return outputs.length;
    }

    @Override
    public double predict(int output, double[] perceptions) {
        return outputs[output].predict(perceptions);
    }

    @Override
    public void predictAll(double[] perceptions, double[] predictions) {
        for (int k = 0; k < outputs.length; k++) {
            predictions[k] = outputs[k].predict(perceptions);
        }
    }

    @Override
    public double slopeNorm(int output) {
        return outputs[output].slopeNorm();
    }

    @Override
    public double[] coefficients(int output) {
        return outputs[output].coefficients();
    }

    /** The model of output {@code k} itself, for {@link AffineModelUpdate}, which updates it in place. */
    MillerLocalModel output(int k) {
        return outputs[k];
    }

    @Override
    public AffineLocalModel copy() {
        MillerLocalModel[] models = new MillerLocalModel[outputs.length];
        for (int k = 0; k < models.length; k++) {
            models[k] = outputs[k].copy();
        }
        return new AffineLocalModel(models);
    }

    @Override
    public String toString() {
        return "AffineLocalModel" + Arrays.toString(outputs);
    }
}
