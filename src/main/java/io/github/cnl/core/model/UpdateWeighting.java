package io.github.cnl.core.model;

/**
 * How a model update gives {@code m} situations the weight {@code w} against the current model, which
 * is represented by artificial situations drawn around the centre of the validity box and labelled by
 * it (ALGORITHM.md §6).
 */
public enum UpdateWeighting {

    /**
     * The paper's form, and the original's: {@code N_a = max(ceil(m (1 - w) / w), n + 2)} artificial
     * situations, each real situation repeated {@code max(1, round(N_a w / (m (1 - w))))} times, all of
     * unit weight: the rows, draws and order of {@link MillerLocalModel#update} exactly.
     */
    ARTIFICIAL_SITUATIONS,

    /**
     * The weight as row weights: {@code n + 2} artificial situations sharing {@code 1 - w} and the
     * {@code m} real situations sharing {@code w}, i.e. each real row weighs
     * {@code (n + 2) w / (m (1 - w))} artificial ones (at most {@value MillerLocalModel#MAX_REPETITIONS},
     * the cap of the other form, which only matters for {@code w} close to 1). Fewer rows, the same
     * shares without rounding; the draws are those of the first {@code n + 2} artificial situations of
     * the other form.
     */
    ROW_WEIGHTS
}
