package io.github.cnl.tasks.arm;

import io.github.cnl.core.ContextLearner;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.LearnerOptions;
import io.github.cnl.core.LearnerSnapshot;
import io.github.cnl.core.LearnerStatistics;
import io.github.cnl.core.SeededRandom;
import io.github.cnl.tasks.Episode;
import java.util.Objects;
import java.util.function.UnaryOperator;

/**
 * The context learner as an inverse model, set up as in the paper's arm study (docs/SPECIFICATION.md §11):
 * an {@link InverseKinematicsTask} in centiradians, perceptions {@code (x, y, θ1..θ_{n−1})}, oracle
 * {@code θn}, and exploitation with the goal's {@code (x, y)} as sub-perceptions. It needs the data
 * only.
 *
 * <p>Given the same training postures in the same order and the same {@link Parameters}, it builds
 * exactly the learner of the paper's episode as the command line runs it ({@code cnl run}), whose
 * learner's seed is {@link #learnerSeed(long)}: {@code SeededRandom.derive(episodeSeed,
 * Episode.LEARNER_STREAM)} (exploration uses {@link Episode#EXPLORATION_STREAM}, goals
 * {@link Episode#GOAL_STREAM}). Training again continues the same learner with more situations.
 */
public final class LearnerInverseModel implements InverseModel {

    /**
     * The learner's parameters that a comparison chooses; the others keep {@link LearnerConfig}'s
     * defaults, as in the paper's episode.
     *
     * @param precisionRange ρ in (0, 1]
     * @param neighborhoodMultiplier k_N, finite and &ge; 0; 0 turns cooperation off
     * @param errorMargin ε, finite and &gt; 0, in centiradians
     * @param endogenousWeight w_endo in (0, 1)
     * @param seed the learner's seed
     */
    public record Parameters(double precisionRange, double neighborhoodMultiplier, double errorMargin,
            double endogenousWeight, long seed) {

        /**
         * Validates the values by their declarations ({@link LearnerOptions}), as {@link LearnerConfig} does.
         *
         * @param precisionRange ρ in (0, 1]
         * @param neighborhoodMultiplier k_N, finite and &ge; 0; 0 turns cooperation off
         * @param errorMargin ε, finite and &gt; 0, in centiradians
         * @param endogenousWeight w_endo in (0, 1)
         * @param seed the learner's seed
         * @throws IllegalArgumentException naming the first value out of its range
         */
        public Parameters {
            LearnerOptions.PRECISION_RANGE.check(precisionRange);
            LearnerOptions.NEIGHBORHOOD_MULTIPLIER.check(neighborhoodMultiplier);
            LearnerOptions.ERROR_MARGIN.check(errorMargin);
            LearnerOptions.ENDOGENOUS_WEIGHT.check(endogenousWeight);
        }

        /**
         * {@return these parameters with {@code kN}}
         *
         * @param kN another neighbourhood multiplier, finite and &ge; 0
         */
        public Parameters withNeighborhoodMultiplier(double kN) {
            return new Parameters(precisionRange, kN, errorMargin, endogenousWeight, seed);
        }

        /**
         * {@return these parameters with {@code learnerSeed}}
         *
         * @param learnerSeed another seed
         */
        public Parameters withSeed(long learnerSeed) {
            return new Parameters(precisionRange, neighborhoodMultiplier, errorMargin, endogenousWeight,
                    learnerSeed);
        }

        /**
         * The configuration the paper's episode builds from the same values.
         *
         * @param perceptions the task's number of perceptions
         * @return the learner's configuration
         */
        LearnerConfig config(int perceptions) {
            return LearnerConfig.builder().perceptions(perceptions).errorMargin(errorMargin)
                    .precisionRange(precisionRange).neighborhoodMultiplier(neighborhoodMultiplier)
                    .endogenousWeight(endogenousWeight).learningWeight(LearnerConfig.DEFAULT_LEARNING_WEIGHT)
                    .seed(seed).build();
        }
    }

    private final String name;
    private final InverseKinematicsTask task;
    private final ContextLearner learner;
    private final AnswerRule rule;
    private boolean trained;

    /**
     * An inverse model answering with the paper's exploitation.
     *
     * @param name the name to report, not blank
     * @param arm the arm whose postures the learner will see, with at least 2 joints
     * @param parameters the learner's parameters
     * @throws IllegalArgumentException if the name is blank or the arm has fewer than 2 joints
     */
    public LearnerInverseModel(String name, PlanarArm arm, Parameters parameters) {
        this(name, arm, parameters, AnswerRule.PAPER, UnaryOperator.identity());
    }

    /**
     * An inverse model answering with the given rule.
     *
     * @param name the name to report, not blank
     * @param arm the arm whose postures the learner will see, with at least 2 joints
     * @param parameters the learner's parameters
     * @param rule how the trained learner answers a goal
     * @throws IllegalArgumentException if the name is blank or the arm has fewer than 2 joints
     */
    public LearnerInverseModel(String name, PlanarArm arm, Parameters parameters, AnswerRule rule) {
        this(name, arm, parameters, rule, UnaryOperator.identity());
    }

    /**
     * An inverse model answering with the given rule, its learner given further options.
     *
     * @param name the name to report, not blank
     * @param arm the arm whose postures the learner will see, with at least 2 joints
     * @param parameters the learner's parameters
     * @param rule how the trained learner answers a goal
     * @param options sets the learner's options beyond those parameters (the update's weighting, the
     *     neighbourhood cap) on the configuration the parameters give
     *     ({@link LearnerConfig#withOptions}: they must keep its perceptions and output)
     * @throws IllegalArgumentException if the name is blank, the arm has fewer than 2 joints or the
     *     options give no configuration or one of another shape
     */
    public LearnerInverseModel(String name, PlanarArm arm, Parameters parameters, AnswerRule rule,
            UnaryOperator<LearnerConfig> options) {
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(rule, "rule");
        Objects.requireNonNull(options, "options");
        if (name.isBlank()) {
            throw new IllegalArgumentException("name must not be blank");
        }
        Objects.requireNonNull(arm, "arm");
        Objects.requireNonNull(parameters, "parameters");
        this.name = name;
        this.task = new InverseKinematicsTask(arm, AngleUnit.CENTIRADIAN);
        this.learner = new ContextLearner(parameters.config(task.perceptions()).withOptions(options));
        this.rule = rule;
    }

    /**
     * {@return the seed the paper's episode gives the learner: {@code derive(episodeSeed, 3)}}
     *
     * @param episodeSeed an episode's seed
     */
    public static long learnerSeed(long episodeSeed) {
        return SeededRandom.derive(episodeSeed, Episode.LEARNER_STREAM);
    }

    @Override
    public String name() {
        return name;
    }

    /**
     * Learns one exogenous situation per posture, in training order.
     *
     * @throws IllegalArgumentException if the postures do not have the task's number of joints
     */
    @Override
    public void train(TrainingSet data) {
        Objects.requireNonNull(data, "data");
        int joints = task.perceptions() - 1;
        if (data.joints() != joints) {
            throw new IllegalArgumentException("data must have " + joints + " joints, got " + data.joints());
        }
        for (int i = 0; i < data.size(); i++) {
            double[] posture = data.posture(i);
            learner.learn(task.perceptions(posture), task.oracle(posture));
        }
        trained = true;
    }

    /**
     * @return the centres of the answering context's ranges for θ1..θ_{n−1} and its prediction for
     *     θn, in radians, the context chosen and θn decoded by the model's {@link AnswerRule}
     * @throws IllegalStateException if the model was not trained
     */
    @Override
    public double[] solve(Point2 goal) {
        Objects.requireNonNull(goal, "goal");
        if (!trained) {
            throw new IllegalStateException(name + " must be trained before it solves");
        }
        return rule.posture(learner, task, goal);
    }

    /** {@return how the model answers a goal} */
    public AnswerRule rule() {
        return rule;
    }

    /** {@return the learner's counters} */
    public LearnerStatistics statistics() {
        return learner.statistics();
    }

    /** {@return the learner's configuration} */
    public LearnerConfig config() {
        return learner.config();
    }

    /** {@return a snapshot of the learner's contexts and counters} */
    public LearnerSnapshot snapshot() {
        return learner.snapshot();
    }
}
