package io.github.cnl.core;

/**
 * How the error of a context's prediction against a learning situation {@code (P, O)} is measured
 * when it is judged good or bad (docs/SPECIFICATION.md §5, step 2).
 */
public enum PredictionError {
    /** {@code |f(P) - O|}: the paper's "distance to the learning situation". The default. */
    ABSOLUTE,
    /**
     * The orthogonal distance from {@code (P, O)} to the hyperplane of {@code f}:
     * {@code |f(P) - O| / sqrt(1 + sum a_i^2)}, as the original implementation measures it; smaller
     * than {@link #ABSOLUTE} where the slopes are steep.
     */
    ORTHOGONAL
}
