package io.github.cnl.core;

import io.github.cnl.core.model.ArtificialSpread;
import io.github.cnl.core.model.UpdateWeighting;
import java.util.List;

/**
 * The options of a {@link LearnerConfig}, each declared once (docs/SPECIFICATION.md §3): its name,
 * the name of its axis in the studies, its default, the values it accepts and one line of
 * documentation. {@link LearnerConfig}'s checks, the learner file's fields and the studies' axes are
 * made from these declarations.
 *
 * <p>Adding an option is one declaration here (added to {@link #SCALARS} in the learner file's
 * order), its component, builder setter and check in {@link LearnerConfig}, and the rule that uses it.
 */
public final class LearnerOptions {

    /** The error margin ε of every output ({@link LearnerConfig.Builder#errorMargin(double)}); the learner file holds one per output. */
    public static final LearnerOption<Double> ERROR_MARGIN = LearnerOption.declare("errorMargin", Double.class)
            .axis("error_margin").byDefault(LearnerConfig.DEFAULT_ERROR_MARGIN)
            .accepts(v -> v > 0 && Double.isFinite(v), "finite and > 0")
            .doc("Error margin ε > 0 of every output, in the output's units")
            .access(LearnerConfig::errorMargin, LearnerConfig.Builder::errorMargin);

    /** The precision range ρ: the creation radius of a context is ρ times the span seen. */
    public static final LearnerOption<Double> PRECISION_RANGE = LearnerOption.declare("precisionRange", Double.class)
            .axis("precision").byDefault(LearnerConfig.DEFAULT_PRECISION_RANGE)
            .accepts(v -> v > 0 && v <= 1, "in (0, 1]")
            .doc("Precision range ρ, in (0, 1]").alwaysWritten()
            .access(LearnerConfig::precisionRange, LearnerConfig.Builder::precisionRange);

    /** The neighbourhood multiplier k_N: the neighbourhood radius in creation radii; 0 turns cooperation off. */
    public static final LearnerOption<Double> NEIGHBORHOOD_MULTIPLIER = LearnerOption
            .declare("neighborhoodMultiplier", Double.class)
            .axis("neighborhood").byDefault(0.0)
            .accepts(v -> v >= 0 && Double.isFinite(v), "finite and >= 0")
            .doc("Neighbourhood multiplier k_N >= 0, 0 = no cooperation").alwaysWritten()
            .access(LearnerConfig::neighborhoodMultiplier, LearnerConfig.Builder::neighborhoodMultiplier);

    /** The weight w_endo of the endogenous situations in a model update. */
    public static final LearnerOption<Double> ENDOGENOUS_WEIGHT = LearnerOption
            .declare("endogenousWeight", Double.class)
            .axis("endogenous_weight").byDefault(LearnerConfig.DEFAULT_ENDOGENOUS_WEIGHT)
            .accepts(v -> v >= LearnerConfig.MIN_WEIGHT && v < 1, "in [" + LearnerConfig.MIN_WEIGHT + ", 1)")
            .because(" (a weight w costs about m (1 - w) / w rows per update of m situations)")
            .doc("Weight of endogenous situations, in [" + LearnerConfig.MIN_WEIGHT + ", 1)").alwaysWritten()
            .access(LearnerConfig::endogenousWeight, LearnerConfig.Builder::endogenousWeight);

    /** The weight w_exo of one exogenous situation in a model update. */
    public static final LearnerOption<Double> LEARNING_WEIGHT = LearnerOption.declare("learningWeight", Double.class)
            .axis("learning_weight").byDefault(LearnerConfig.DEFAULT_LEARNING_WEIGHT)
            .accepts(v -> v >= LearnerConfig.MIN_WEIGHT && v <= 1, "in [" + LearnerConfig.MIN_WEIGHT + ", 1]")
            .because(" (a weight w costs about (1 - w) / w rows per update)")
            .doc("Weight of one exogenous situation, in [" + LearnerConfig.MIN_WEIGHT + ", 1]").alwaysWritten()
            .access(LearnerConfig::learningWeight, LearnerConfig.Builder::learningWeight);

    /**
     * The count of absorbed situations below which a context is young and updates its model whatever
     * its judgement; its default depends on the number of perceptions n: n + 3.
     */
    public static final LearnerOption<Integer> YOUNG_SITUATIONS = LearnerOption
            .declare("youngSituations", Integer.class)
            .axis("young_situations")
            .accepts(v -> v >= 0, ">= 0")
            .doc("Absorbed situations below which a context is young and updates whatever its judgement"
                    + " (default n + 3; 0 or 1 = off)").alwaysWritten()
            .access(LearnerConfig::youngSituations, LearnerConfig.Builder::youngSituations);

    /** How the error of a prediction is measured. */
    public static final LearnerOption<PredictionError> PREDICTION_ERROR = LearnerOption
            .declare("predictionError", PredictionError.class)
            .axis("prediction_error").byDefault(PredictionError.ABSOLUTE)
            .doc("How the error of a prediction is measured").alwaysWritten()
            .access(LearnerConfig::predictionError, LearnerConfig.Builder::predictionError);

    /** How a model update gives its situations their weight. */
    public static final LearnerOption<UpdateWeighting> UPDATE_WEIGHTING = LearnerOption
            .declare("updateWeighting", UpdateWeighting.class)
            .axis("update_weighting").byDefault(UpdateWeighting.ARTIFICIAL_SITUATIONS)
            .doc("Model update: artificial (the paper's artificial situations) or rows (the weight as row"
                    + " weights, n + 2 artificial situations)")
            .access(LearnerConfig::updateWeighting, LearnerConfig.Builder::updateWeighting);

    /** The most neighbours a cycle keeps, the nearest; {@value LearnerConfig#NO_NEIGHBORHOOD_CAP} for none. */
    public static final LearnerOption<Integer> NEIGHBORHOOD_CAP = LearnerOption
            .declare("neighborhoodCap", Integer.class)
            .axis("neighborhood_cap").byDefault(LearnerConfig.NO_NEIGHBORHOOD_CAP)
            .accepts(v -> v >= 0, ">= 1, or " + LearnerConfig.NO_NEIGHBORHOOD_CAP + " for none")
            .doc("Most neighbours of a cycle, the nearest kept, 0 = no cap (the paper's radius only)")
            .access(LearnerConfig::neighborhoodCap, LearnerConfig.Builder::neighborhoodCap);

    /** How a prediction with every perception given is answered by default. */
    public static final LearnerOption<AnswerMode> ANSWER = LearnerOption.declare("answer", AnswerMode.class)
            .axis("answer").byDefault(AnswerMode.PAPER)
            .doc("Answer of a full prediction: paper (the best context's model) or pooled (the contexts around"
                    + " the query)")
            .access(LearnerConfig::answer, LearnerConfig.Builder::answer);

    /** The spread of the artificial situations of an update. */
    public static final LearnerOption<ArtificialSpread> ARTIFICIAL_SPREAD = LearnerOption
            .declare("artificialSpread", ArtificialSpread.class)
            .axis("artificial_spread").byDefault(ArtificialSpread.PAPER)
            .doc("Spread of an update's artificial situations: paper or spans (unit-free with fixed ranges)")
            .access(LearnerConfig::artificialSpread, LearnerConfig.Builder::artificialSpread);

    /**
     * The options of one value per learner, in the learner file's order: those
     * {@link LearnerOption#alwaysWritten() always written} first (before the seed and the perception
     * ranges), then those written only when not their default.
     */
    public static final List<LearnerOption<?>> SCALARS = List.of(PRECISION_RANGE, NEIGHBORHOOD_MULTIPLIER,
            ENDOGENOUS_WEIGHT, LEARNING_WEIGHT, YOUNG_SITUATIONS, PREDICTION_ERROR, UPDATE_WEIGHTING,
            NEIGHBORHOOD_CAP, ANSWER, ARTIFICIAL_SPREAD);

    private LearnerOptions() {
    }
}
