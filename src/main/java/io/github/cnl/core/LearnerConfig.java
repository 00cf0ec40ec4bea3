package io.github.cnl.core;

import io.github.cnl.core.model.ArtificialSpread;
import io.github.cnl.core.model.UpdateWeighting;
import java.util.Arrays;
import java.util.Objects;
import java.util.function.UnaryOperator;

/**
 * The parameters of a {@link ContextLearner} (docs/SPECIFICATION.md §3): immutable, validated by
 * {@link #builder()} and by the canonical constructor alike.
 *
 * <p>A learner learns m &ge; 1 outputs of the same n perceptions; each output k has its own error
 * margin ε<sub>k</sub>, in that output's units: a prediction is good when every output is within
 * its own margin.
 *
 * @param perceptions number of perceptions n, in [1, {@value #MAX_PERCEPTIONS}]
 * @param outputs number of outputs m, at least 1
 * @param errorMargins ε<sub>k</sub> &gt; 0 for each output k: a prediction is good when every
 *     output's error is at most its margin (m values)
 * @param precisionRange ρ in (0, 1]: the creation radius of a context is ρ times the span seen
 * @param neighborhoodMultiplier k_N &ge; 0: the neighbourhood radius in creation radii; 0 turns
 *     cooperation off
 * @param endogenousWeight w_endo in [{@value #MIN_WEIGHT}, 1): weight of the endogenous situations in a model update
 * @param learningWeight w_exo in [{@value #MIN_WEIGHT}, 1]: weight of one exogenous situation in a model update
 * @param youngSituations a context that has absorbed fewer exogenous situations than this is young
 *     and updates its model whatever its judgement; 0 or 1 turns that off
 * @param predictionError how the error of a prediction is measured
 * @param seed the only source of randomness
 * @param perceptionRanges the perception ranges fixed by the user, whose spans replace the spans
 *     seen in every scale (docs/SPECIFICATION.md §4); null, the default, to measure the spans from the
 *     data as the paper does
 * @param updateWeighting how a model update gives its situations their weight
 *     ({@link UpdateWeighting#ARTIFICIAL_SITUATIONS}, the paper's form, by default)
 * @param neighborhoodCap the most neighbours a cycle activates and asks for endogenous situations, the
 *     nearest to the situation kept; {@value #NO_NEIGHBORHOOD_CAP} for none (the paper: the radius only)
 * @param answer how a prediction with every perception given is answered by default
 *     ({@link AnswerMode#PAPER}, the paper's rule, by default); learning does not depend on it
 * @param artificialSpread the spread of the artificial situations of an update
 *     ({@link ArtificialSpread#PAPER}, the paper's, by default; {@link ArtificialSpread#SPANS} with
 *     fixed perception ranges makes the learner unit-free)
 */
public record LearnerConfig(
        int perceptions,
        int outputs,
        double[] errorMargins,
        double precisionRange,
        double neighborhoodMultiplier,
        double endogenousWeight,
        double learningWeight,
        int youngSituations,
        PredictionError predictionError,
        long seed,
        PerceptionRanges perceptionRanges,
        UpdateWeighting updateWeighting,
        int neighborhoodCap,
        AnswerMode answer,
        ArtificialSpread artificialSpread) {

    /**
     * The most perceptions a learner takes, {@value}: the largest fit its local models make.
     */
    public static final int MAX_PERCEPTIONS = 10_000;

    /** The paper's error margin in the arm study. */
    public static final double DEFAULT_ERROR_MARGIN = 1.0;
    /** The paper's larger precision range. */
    public static final double DEFAULT_PRECISION_RANGE = 0.03;
    /** The paper's endogenous weight. */
    public static final double DEFAULT_ENDOGENOUS_WEIGHT = 0.1;
    /** The original implementation's weight of an exogenous situation. */
    public static final double DEFAULT_LEARNING_WEIGHT = 0.1;
    /**
     * The smallest weight accepted: an update of m situations at weight w fits about
     * {@code m (1 - w) / w} artificial rows (docs/SPECIFICATION.md §7), so smaller weights would cost
     * seconds and then all the memory per cycle for a change of the model below 0.1 %.
     */
    public static final double MIN_WEIGHT = 1e-3;
    /** The {@link #neighborhoodCap()} that caps nothing: the neighbourhood is the paper's radius only. */
    public static final int NO_NEIGHBORHOOD_CAP = 0;

    /**
     * Validates every parameter; the messages name the parameter and the accepted range.
     *
     * @param perceptions number of perceptions n, in [1, {@value #MAX_PERCEPTIONS}]
     * @param outputs number of outputs m, at least 1
     * @param errorMargins ε<sub>k</sub>, finite and &gt; 0, one per output (copied)
     * @param precisionRange ρ in (0, 1]: the creation radius of a context is ρ times the span seen
     * @param neighborhoodMultiplier k_N &ge; 0: the neighbourhood radius in creation radii; 0 turns
     *     cooperation off
     * @param endogenousWeight w_endo in [{@value #MIN_WEIGHT}, 1): weight of the endogenous situations in a model update
     * @param learningWeight w_exo in [{@value #MIN_WEIGHT}, 1]: weight of one exogenous situation in a model update
     * @param youngSituations a context that has absorbed fewer exogenous situations than this is young
     *     and updates its model whatever its judgement; 0 or 1 turns that off
     * @param predictionError how the error of a prediction is measured
     * @param seed the only source of randomness
     * @param perceptionRanges the perception ranges fixed by the user, one per perception, or null to
     *     measure the spans from the data (the paper's)
     * @param updateWeighting how a model update gives its situations their weight
     * @param neighborhoodCap the most neighbours kept, the nearest, &ge; 1, or {@value #NO_NEIGHBORHOOD_CAP}
     *     for none
     * @param answer how a prediction with every perception given is answered by default
     * @param artificialSpread the spread of the artificial situations of an update
     * @throws IllegalArgumentException naming the first parameter out of its range
     */
    public LearnerConfig {
        checkPerceptions(perceptions);
        if (outputs < 1) {
            throw new IllegalArgumentException("outputs must be >= 1, got " + outputs);
        }
        Inputs.notNull(errorMargins, "errorMargins");
        if (errorMargins.length != outputs) {
            throw new IllegalArgumentException("errorMargins must hold one margin per output (" + outputs
                    + "), got " + errorMargins.length);
        }
        errorMargins = errorMargins.clone();
        for (int k = 0; k < outputs; k++) {
            LearnerOptions.ERROR_MARGIN.check(errorMargins[k], outputs == 1 ? "errorMargin" : "errorMargins[" + k + "]");
        }
        LearnerOptions.PRECISION_RANGE.check(precisionRange);
        LearnerOptions.NEIGHBORHOOD_MULTIPLIER.check(neighborhoodMultiplier);
        LearnerOptions.ENDOGENOUS_WEIGHT.check(endogenousWeight);
        LearnerOptions.LEARNING_WEIGHT.check(learningWeight);
        LearnerOptions.YOUNG_SITUATIONS.check(youngSituations);
        LearnerOptions.PREDICTION_ERROR.check(predictionError);
        if (perceptionRanges != null && perceptionRanges.perceptions() != perceptions) {
            throw new IllegalArgumentException("perceptionRanges must hold one range per perception (" + perceptions
                    + "), got " + perceptionRanges.perceptions());
        }
        LearnerOptions.UPDATE_WEIGHTING.check(updateWeighting);
        LearnerOptions.NEIGHBORHOOD_CAP.check(neighborhoodCap);
        LearnerOptions.ANSWER.check(answer);
        LearnerOptions.ARTIFICIAL_SPREAD.check(artificialSpread);
    }

    /** {@return whether the neighbourhood is capped in count ({@code neighborhoodCap > 0})} */
    public boolean neighborhoodCapped() {
        return neighborhoodCap != NO_NEIGHBORHOOD_CAP;
    }

    /** {@return ε<sub>k</sub> of every output (a copy)} */
    @Override
    public double[] errorMargins() {
        return errorMargins.clone();
    }

    /**
     * {@return that output's error margin ε<sub>k</sub>}
     *
     * @param output an output index in [0, m)
     * @throws IllegalArgumentException if the index is out of range
     */
    public double errorMargin(int output) {
        if (output < 0 || output >= outputs) {
            throw new IllegalArgumentException("output must be in [0, " + outputs + "), got " + output);
        }
        return errorMargins[output];
    }

    /**
     * {@return the error margin ε of a configuration of one output}
     *
     * @throws IllegalStateException if there are several outputs: use {@link #errorMargin(int)} or
     *     {@link #errorMargins()}
     */
    public double errorMargin() {
        if (outputs != 1) {
            throw new IllegalStateException("errorMargin() is for one output; this configuration has " + outputs
                    + " outputs: use errorMargin(int output) or errorMargins()");
        }
        return errorMargins[0];
    }

    /** Read-only access for the learner, which does not modify the array. */
    double[] errorMarginsView() {
        return errorMargins;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof LearnerConfig c && perceptions == c.perceptions && outputs == c.outputs
                && Arrays.equals(errorMargins, c.errorMargins)
                && Double.compare(precisionRange, c.precisionRange) == 0
                && Double.compare(neighborhoodMultiplier, c.neighborhoodMultiplier) == 0
                && Double.compare(endogenousWeight, c.endogenousWeight) == 0
                && Double.compare(learningWeight, c.learningWeight) == 0
                && youngSituations == c.youngSituations && predictionError == c.predictionError && seed == c.seed
                && Objects.equals(perceptionRanges, c.perceptionRanges)
                && updateWeighting == c.updateWeighting && neighborhoodCap == c.neighborhoodCap
                && answer == c.answer && artificialSpread == c.artificialSpread;
    }

    @Override
    public int hashCode() {
        return Objects.hash(perceptions, outputs, Arrays.hashCode(errorMargins), precisionRange,
                neighborhoodMultiplier, endogenousWeight, learningWeight, youngSituations, predictionError, seed,
                perceptionRanges, updateWeighting, neighborhoodCap, answer, artificialSpread);
    }

    @Override
    public String toString() {
        return "LearnerConfig[perceptions=" + perceptions + ", outputs=" + outputs + ", errorMargins="
                + Arrays.toString(errorMargins) + ", precisionRange=" + precisionRange + ", neighborhoodMultiplier="
                + neighborhoodMultiplier + ", endogenousWeight=" + endogenousWeight + ", learningWeight="
                + learningWeight + ", youngSituations=" + youngSituations + ", predictionError=" + predictionError
                + ", seed=" + seed + (perceptionRanges == null ? "" : ", perceptionRanges=" + perceptionRanges)
                + ", updateWeighting=" + updateWeighting + ", neighborhoodCap=" + neighborhoodCap
                + (answer == AnswerMode.PAPER ? "" : ", answer=" + answer)
                + (artificialSpread == ArtificialSpread.PAPER ? "" : ", artificialSpread=" + artificialSpread) + "]";
    }

    private static void checkPerceptions(int perceptions) {
        if (perceptions < 1 || perceptions > MAX_PERCEPTIONS) {
            throw new IllegalArgumentException("perceptions must be in [1, " + MAX_PERCEPTIONS + "], got "
                    + perceptions);
        }
    }

    /**
     * A configuration of that shape with every option of {@link LearnerOptions} at its default (the
     * young situations at n + 3): where a reader of a stored configuration starts, before it sets
     * each option ({@link LearnerOption#set}). The checks and their messages are the canonical
     * constructor's.
     *
     * @param perceptions number of perceptions n, in [1, {@value #MAX_PERCEPTIONS}]
     * @param outputs number of outputs m, at least 1
     * @param errorMargins ε<sub>k</sub>, finite and &gt; 0, one per output (copied)
     * @param seed the only source of randomness
     * @param perceptionRanges the perception ranges fixed by the user, one per perception, or null
     * @return the configuration
     * @throws IllegalArgumentException naming the first parameter out of its range
     */
    public static LearnerConfig ofShape(int perceptions, int outputs, double[] errorMargins, long seed,
            PerceptionRanges perceptionRanges) {
        return new LearnerConfig(perceptions, outputs, errorMargins, LearnerOptions.PRECISION_RANGE.defaultValue(),
                LearnerOptions.NEIGHBORHOOD_MULTIPLIER.defaultValue(), LearnerOptions.ENDOGENOUS_WEIGHT.defaultValue(),
                LearnerOptions.LEARNING_WEIGHT.defaultValue(), perceptions + 3,
                LearnerOptions.PREDICTION_ERROR.defaultValue(), seed, perceptionRanges,
                LearnerOptions.UPDATE_WEIGHTING.defaultValue(), LearnerOptions.NEIGHBORHOOD_CAP.defaultValue(),
                LearnerOptions.ANSWER.defaultValue(), LearnerOptions.ARTIFICIAL_SPREAD.defaultValue());
    }

    /** {@return a builder with the paper's defaults and no number of perceptions yet} */
    public static Builder builder() {
        return new Builder();
    }

    /**
     * This configuration with a user's options applied: what a learner built for a role (a forward
     * model, an inverse model) takes beyond the parameters of that role, such as the update's
     * weighting or the neighbourhood cap. The role fixes the numbers of perceptions and outputs, so
     * options may change anything but those.
     *
     * @param options returns the configuration to use, given this one
     * @return what {@code options} returned
     * @throws IllegalArgumentException if {@code options} is null, returned no configuration or one of other
     *     numbers of perceptions or outputs
     */
    public LearnerConfig withOptions(UnaryOperator<LearnerConfig> options) {
        Inputs.notNull(options, "options");
        LearnerConfig config = options.apply(this);
        if (config == null) {
            throw new IllegalArgumentException("learner options gave no configuration");
        }
        if (config.perceptions != perceptions || config.outputs != outputs) {
            throw new IllegalArgumentException("learner options must keep the learner's " + perceptions
                    + " perceptions and " + outputs + " outputs, got " + config.perceptions + " and "
                    + config.outputs);
        }
        return config;
    }

    /** {@return a builder holding this configuration's values} */
    public Builder toBuilder() {
        Builder b = new Builder();
        b.perceptions = perceptions;
        b.outputs = outputs;
        if (Arrays.stream(errorMargins).allMatch(e -> e == errorMargins[0])) {
            b.errorMargin = errorMargins[0];
        } else {
            b.errorMargins = errorMargins.clone();
        }
        b.precisionRange = precisionRange;
        b.neighborhoodMultiplier = neighborhoodMultiplier;
        b.endogenousWeight = endogenousWeight;
        b.learningWeight = learningWeight;
        b.youngSituations = youngSituations;
        b.predictionError = predictionError;
        b.seed = seed;
        b.perceptionRanges = perceptionRanges;
        b.updateWeighting = updateWeighting;
        b.neighborhoodCap = neighborhoodCap;
        b.answer = answer;
        b.artificialSpread = artificialSpread;
        return b;
    }

    /** {@return whether cooperative neighbourhood learning is on ({@code neighborhoodMultiplier > 0})} */
    public boolean cooperative() {
        return neighborhoodMultiplier > 0;
    }

    /**
     * Builds a {@link LearnerConfig}. Each setter checks its argument at once and throws
     * {@link IllegalArgumentException} naming it; {@link #build()} requires the number of
     * perceptions. Defaults: one output, ε = 1 for every output, ρ = 0.03, k_N = 0, w_endo = 0.1, w_exo = 0.1,
     * youngSituations = n + 3, {@link PredictionError#ABSOLUTE}, seed 0,
     * {@link UpdateWeighting#ARTIFICIAL_SITUATIONS}, no neighbourhood cap, {@link AnswerMode#PAPER},
     * {@link ArtificialSpread#PAPER}.
     */
    public static final class Builder {
        private int perceptions = -1;
        private int outputs = 1;
        private double errorMargin = LearnerOptions.ERROR_MARGIN.defaultValue();
        private double[] errorMargins;
        private double precisionRange = LearnerOptions.PRECISION_RANGE.defaultValue();
        private double neighborhoodMultiplier = LearnerOptions.NEIGHBORHOOD_MULTIPLIER.defaultValue();
        private double endogenousWeight = LearnerOptions.ENDOGENOUS_WEIGHT.defaultValue();
        private double learningWeight = LearnerOptions.LEARNING_WEIGHT.defaultValue();
        private int youngSituations = -1;
        private PredictionError predictionError = LearnerOptions.PREDICTION_ERROR.defaultValue();
        private long seed;
        private PerceptionRanges perceptionRanges;
        private UpdateWeighting updateWeighting = LearnerOptions.UPDATE_WEIGHTING.defaultValue();
        private int neighborhoodCap = LearnerOptions.NEIGHBORHOOD_CAP.defaultValue();
        private AnswerMode answer = LearnerOptions.ANSWER.defaultValue();
        private ArtificialSpread artificialSpread = LearnerOptions.ARTIFICIAL_SPREAD.defaultValue();

        private Builder() {
        }

        /**
         * {@return this builder}
         *
         * @param n number of perceptions, in [1, {@value LearnerConfig#MAX_PERCEPTIONS}]
         */
        public Builder perceptions(int n) {
            checkPerceptions(n);
            this.perceptions = n;
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param m number of outputs, at least 1
         */
        public Builder outputs(int m) {
            if (m < 1) {
                throw new IllegalArgumentException("outputs must be >= 1, got " + m);
            }
            this.outputs = m;
            return this;
        }

        /**
         * The same error margin for every output; replaces any {@link #errorMargins(double...)}.
         *
         * @param margin ε, finite and &gt; 0
         * @return this builder
         */
        public Builder errorMargin(double margin) {
            LearnerOptions.ERROR_MARGIN.check(margin);
            this.errorMargin = margin;
            this.errorMargins = null;
            return this;
        }

        /**
         * One error margin per output, in output order; {@link #build()} requires as many as
         * {@link #outputs(int)}. Replaces any {@link #errorMargin(double)}.
         *
         * @param margins ε<sub>k</sub>, each finite and &gt; 0, at least one (copied)
         * @return this builder
         */
        public Builder errorMargins(double... margins) {
            Inputs.notNull(margins, "errorMargins");
            if (margins.length == 0) {
                throw new IllegalArgumentException("errorMargins must hold at least one margin, got none");
            }
            for (int k = 0; k < margins.length; k++) {
                LearnerOptions.ERROR_MARGIN.check(margins[k], "errorMargins[" + k + "]");
            }
            this.errorMargins = margins.clone();
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param rho ρ in (0, 1]
         */
        public Builder precisionRange(double rho) {
            this.precisionRange = LearnerOptions.PRECISION_RANGE.check(rho);
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param kN k_N, finite and &ge; 0; 0 turns cooperation off
         */
        public Builder neighborhoodMultiplier(double kN) {
            this.neighborhoodMultiplier = LearnerOptions.NEIGHBORHOOD_MULTIPLIER.check(kN);
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param w w_endo in [{@value #MIN_WEIGHT}, 1)
         */
        public Builder endogenousWeight(double w) {
            this.endogenousWeight = LearnerOptions.ENDOGENOUS_WEIGHT.check(w);
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param w w_exo in [{@value #MIN_WEIGHT}, 1]
         */
        public Builder learningWeight(double w) {
            this.learningWeight = LearnerOptions.LEARNING_WEIGHT.check(w);
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param count the number of absorbed situations below which a context is young, &ge; 0
         */
        public Builder youngSituations(int count) {
            this.youngSituations = LearnerOptions.YOUNG_SITUATIONS.check(count);
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param kind how prediction errors are measured
         */
        public Builder predictionError(PredictionError kind) {
            this.predictionError = LearnerOptions.PREDICTION_ERROR.check(kind);
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param seed the seed of the learner's random generator
         */
        public Builder seed(long seed) {
            this.seed = seed;
            return this;
        }

        /**
         * Fixes the range of each perception (docs/SPECIFICATION.md §4, "Units and scales"): its span
         * {@code max[i] - min[i]} replaces the span of the values seen in the creation radius, the
         * maximum range length, the approximation error distance, the neighbourhood radius and the
         * distances, so an outlier cannot widen them and the scales follow the units the ranges are
         * given in. Values outside the ranges are still learnt; they do not change the spans.
         *
         * @param min the lower end of each perception's range, finite, one per perception (copied)
         * @param max the upper end, finite and &gt; {@code min[i]}, one per perception (copied)
         * @return this builder
         * @throws IllegalArgumentException if a value is not finite, {@code min[i] >= max[i]}, or the
         *     lengths differ or are 0; {@link #build()} checks the length against the perceptions
         */
        public Builder perceptionRanges(double[] min, double[] max) {
            this.perceptionRanges = new PerceptionRanges(min, max);
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param weighting how a model update gives its situations their weight
         */
        public Builder updateWeighting(UpdateWeighting weighting) {
            this.updateWeighting = LearnerOptions.UPDATE_WEIGHTING.check(weighting);
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param cap the most neighbours a cycle keeps, the nearest to the situation, &ge; 1, or
         *     {@value LearnerConfig#NO_NEIGHBORHOOD_CAP} for none (the paper's radius only)
         */
        public Builder neighborhoodCap(int cap) {
            this.neighborhoodCap = LearnerOptions.NEIGHBORHOOD_CAP.check(cap);
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param mode how a prediction with every perception given is answered by default
         *     ({@link AnswerMode#PAPER}, the paper's rule, unless set)
         */
        public Builder answer(AnswerMode mode) {
            this.answer = LearnerOptions.ANSWER.check(mode);
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param spread the spread of the artificial situations of an update ({@link ArtificialSpread#PAPER}
         *     unless set)
         */
        public Builder artificialSpread(ArtificialSpread spread) {
            this.artificialSpread = LearnerOptions.ARTIFICIAL_SPREAD.check(spread);
            return this;
        }

        /**
         * {@return the configuration}
         *
         * @throws IllegalStateException if the number of perceptions was not set, or
         *     {@link #errorMargins(double...)} gave another number of margins than of outputs, or
         *     {@link #perceptionRanges(double[], double[])} another number of ranges than of perceptions
         */
        public LearnerConfig build() {
            if (perceptions < 1) {
                throw new IllegalStateException("perceptions must be set (>= 1) before build()");
            }
            double[] margins;
            if (errorMargins == null) {
                margins = new double[outputs];
                Arrays.fill(margins, errorMargin);
            } else if (errorMargins.length != outputs) {
                throw new IllegalStateException("errorMargins gave " + errorMargins.length + " margins for "
                        + outputs + " outputs: give one per output, or one for all with errorMargin(double)");
            } else {
                margins = errorMargins;
            }
            if (perceptionRanges != null && perceptionRanges.perceptions() != perceptions) {
                throw new IllegalStateException("perceptionRanges gave " + perceptionRanges.perceptions()
                        + " ranges for " + perceptions + " perceptions: give one per perception");
            }
            int young = youngSituations >= 0 ? youngSituations : perceptions + 3;
            return new LearnerConfig(perceptions, outputs, margins, precisionRange, neighborhoodMultiplier,
                    endogenousWeight, learningWeight, young, predictionError, seed, perceptionRanges, updateWeighting,
                    neighborhoodCap, answer, artificialSpread);
        }
    }
}
