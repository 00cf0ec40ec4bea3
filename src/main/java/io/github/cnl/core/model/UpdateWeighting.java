package io.github.cnl.core.model;

/**
 * How a model update gives {@code m} situations the weight {@code w} against the current model, which
 * is represented by artificial situations drawn around the centre of the validity box and labelled by
 * it (docs/SPECIFICATION.md §7).
 */
public enum UpdateWeighting {

    /**
     * The paper's form, and the original's: {@code N_a = max(ceil(m (1 - w) / w), n + 2)} artificial
     * situations, each real situation repeated {@code max(1, round(N_a w / (m (1 - w))))} times, all of
     * unit weight: the rows, draws and order of the tests' reference update (Commons Math's, row by row) exactly.
     */
    ARTIFICIAL_SITUATIONS,

    /**
     * The weight as row weights: {@code n + 2} artificial situations sharing {@code 1 - w} and the
     * {@code m} real situations sharing {@code w}, i.e. each real row weighs
     * {@code (n + 2) w / (m (1 - w))} artificial ones (at most {@value MillerLocalModel#MAX_REPETITIONS},
     * the cap of the other form, which only matters for {@code w} close to 1). Fewer rows, the same
     * shares without rounding; the draws are those of the first {@code n + 2} artificial situations of
     * the other form. Not the same update: {@code n + 2} rows represent the current model less firmly
     * than {@code N_a}, so the situations move the fit at the centre of the box by more than {@code w}
     * (measured at n = 2 with ten situations spread like the artificial ones, 3000 trials: 0.19 at
     * w = 0.1, 0.38 at 0.3, 0.54 at 0.5, against 0.10, 0.29 and 0.50 in the paper's form).
     */
    ROW_WEIGHTS
}
