package io.github.cnl.core;

import java.util.Arrays;

/**
 * An immutable view of one context agent at a moment: its validity ranges, its confidence and the
 * coefficients of its local affine model {@code f(P) = a_0 + sum a_i p_i}.
 *
 * @param id the context's id, counted per learner in creation order
 * @param start the start of each validity range (a defensive copy)
 * @param end the end of each validity range (a defensive copy)
 * @param confidence the context's confidence
 * @param coefficients {@code a_0, a_1, ..., a_n} (a defensive copy)
 */
public record ContextSnapshot(long id, double[] start, double[] end, int confidence, double[] coefficients) {

    /**
     * Copies the arrays.
     *
     * @param id the context's id, counted per learner in creation order
     * @param start the start of each validity range (copied)
     * @param end the end of each validity range (copied)
     * @param confidence the context's confidence
     * @param coefficients {@code a_0, a_1, ..., a_n} (copied)
     */
    public ContextSnapshot {
        start = start.clone();
        end = end.clone();
        coefficients = coefficients.clone();
    }

    /** @return the start of each validity range (a copy) */
    @Override
    public double[] start() {
        return start.clone();
    }

    /** @return the end of each validity range (a copy) */
    @Override
    public double[] end() {
        return end.clone();
    }

    /** @return {@code a_0, a_1, ..., a_n} (a copy) */
    @Override
    public double[] coefficients() {
        return coefficients.clone();
    }

    /** @return the number of perceptions */
    public int dimension() {
        return start.length;
    }

    /**
     * @param i a perception index
     * @return the start of range {@code i}
     */
    public double start(int i) {
        return start[i];
    }

    /**
     * @param i a perception index
     * @return the end of range {@code i}
     */
    public double end(int i) {
        return end[i];
    }

    /**
     * @param i a perception index
     * @return the centre of range {@code i}
     */
    public double center(int i) {
        return (start[i] + end[i]) / 2;
    }

    /**
     * @param perceptions a perception vector of the context's dimension
     * @return the model's prediction at it
     */
    public double predict(double[] perceptions) {
        double y = coefficients[0];
        for (int i = 0; i < perceptions.length; i++) {
            y += coefficients[i + 1] * perceptions[i];
        }
        return y;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof ContextSnapshot c && id == c.id && confidence == c.confidence
                && Arrays.equals(start, c.start) && Arrays.equals(end, c.end)
                && Arrays.equals(coefficients, c.coefficients);
    }

    @Override
    public int hashCode() {
        int h = Long.hashCode(id);
        h = 31 * h + confidence;
        h = 31 * h + Arrays.hashCode(start);
        h = 31 * h + Arrays.hashCode(end);
        return 31 * h + Arrays.hashCode(coefficients);
    }

    @Override
    public String toString() {
        return "ContextSnapshot[id=" + id + ", start=" + Arrays.toString(start) + ", end=" + Arrays.toString(end)
                + ", confidence=" + confidence + ", coefficients=" + Arrays.toString(coefficients) + "]";
    }
}
