package io.github.cnl.core;

import java.util.Arrays;

/**
 * The full state of one context agent, for saving and restoring a learner exactly.
 *
 * @param id the context's id
 * @param start the start of each validity range
 * @param end the end of each validity range
 * @param confidence the confidence
 * @param coefficients {@code a_0, ..., a_n} of the local model
 * @param absorbed exogenous situations absorbed by the model (creation, good judgements, young
 *     updates, extensions)
 */
public record ContextState(long id, double[] start, double[] end, int confidence, double[] coefficients,
        int absorbed) {

    /**
     * Copies the arrays and checks their consistency.
     *
     * @param id the context's id
     * @param start the start of each validity range
     * @param end the end of each validity range
     * @param confidence the confidence
     * @param coefficients {@code a_0, ..., a_n} of the local model
     * @param absorbed exogenous situations absorbed by the model (creation, good judgements, young
     *     updates, extensions)
     * @throws IllegalArgumentException if the lengths do not fit one dimension, a range is not finite
     *     with start &lt; end, a coefficient is not finite or absorbed &lt; 0
     */
    public ContextState {
        start = start.clone();
        end = end.clone();
        coefficients = coefficients.clone();
        if (start.length != end.length || coefficients.length != start.length + 1) {
            throw new IllegalArgumentException("context " + id + ": " + start.length + " starts, " + end.length
                    + " ends and " + coefficients.length + " coefficients do not fit one dimension");
        }
        for (int i = 0; i < start.length; i++) {
            if (!(start[i] < end[i]) || !Double.isFinite(start[i]) || !Double.isFinite(end[i])) {
                throw new IllegalArgumentException("context " + id + ": range " + i + " [" + start[i] + ", "
                        + end[i] + "] must be finite with start < end");
            }
        }
        for (double a : coefficients) {
            if (!Double.isFinite(a)) {
                throw new IllegalArgumentException("context " + id + ": coefficient " + a + " is not finite");
            }
        }
        if (absorbed < 0) {
            throw new IllegalArgumentException("context " + id + ": absorbed must be >= 0, got " + absorbed);
        }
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

    /** @return {@code a_0, ..., a_n} of the local model (a copy) */
    @Override
    public double[] coefficients() {
        return coefficients.clone();
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof ContextState c && id == c.id && confidence == c.confidence && absorbed == c.absorbed
                && Arrays.equals(start, c.start) && Arrays.equals(end, c.end)
                && Arrays.equals(coefficients, c.coefficients);
    }

    @Override
    public int hashCode() {
        return Long.hashCode(id) * 31 + Arrays.hashCode(start) * 17 + Arrays.hashCode(end) + confidence;
    }
}
