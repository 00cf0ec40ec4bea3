package io.github.cnl.reach;

import io.github.cnl.core.ContextLearner;
import io.github.cnl.core.Exploitation;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.LearnerSnapshot;
import io.github.cnl.core.LearnerStatistics;
import io.github.cnl.tasks.arm.AngleUnit;
import io.github.cnl.tasks.arm.Angles;
import io.github.cnl.tasks.arm.LearnerInverseModel;
import java.util.Objects;
import java.util.function.UnaryOperator;

/**
 * The paper's inverse model (docs/SPECIFICATION.md §14) for a task space of d coordinates: one context
 * learner whose perceptions are the observed position (x<sub>1</sub>..x<sub>d</sub>) and the angles
 * θ<sub>1</sub>..θ<sub>n−1</sub>, and whose oracle is θ<sub>n</sub>, angles wrapped to [−π, π) in
 * centiradians; exploited with the goal's coordinates as sub-perceptions. For d = 2 it is exactly
 * {@link LearnerInverseModel} with the same parameters (the same perceptions, configuration and
 * answers), except that the position it learns is the one observed, given with the posture. Not
 * thread-safe.
 */
public final class InverseLearner implements ObservationLearner {

    private static final AngleUnit UNIT = AngleUnit.CENTIRADIAN;

    private final int joints;
    private final int dimension;
    private final ContextLearner learner;
    private final int[] goalIndices;
    private final double[] perceptions;

    /**
     * A learner that has learnt nothing yet.
     *
     * @param joints the number of joints n, &ge; 2 (θ<sub>n</sub> is the oracle)
     * @param taskDimension the number of coordinates d, &ge; 1
     * @param parameters the learner's parameters, as {@link LearnerInverseModel}'s
     * @throws IllegalArgumentException if a count is out of range
     */
    public InverseLearner(int joints, int taskDimension, LearnerInverseModel.Parameters parameters) {
        this(joints, taskDimension, parameters, UnaryOperator.identity());
    }

    /**
     * A learner that has learnt nothing yet, with options beyond its parameters.
     *
     * @param joints the number of joints n, &ge; 2 (θ<sub>n</sub> is the oracle)
     * @param taskDimension the number of coordinates d, &ge; 1
     * @param parameters the learner's parameters, as {@link LearnerInverseModel}'s
     * @param options sets the learner's options beyond those parameters (the update's weighting, the
     *     neighbourhood cap) on the configuration they give; it must keep d + n − 1 perceptions and
     *     one output
     * @throws IllegalArgumentException if a count is out of range or the options change the
     *     perceptions or outputs
     */
    public InverseLearner(int joints, int taskDimension, LearnerInverseModel.Parameters parameters,
            UnaryOperator<LearnerConfig> options) {
        if (joints < 2) {
            throw new IllegalArgumentException("joints must be >= 2 for an inverse model (the last angle is the"
                    + " oracle), got " + joints);
        }
        if (taskDimension < 1) {
            throw new IllegalArgumentException("taskDimension must be >= 1, got " + taskDimension);
        }
        Objects.requireNonNull(parameters, "parameters");
        this.joints = joints;
        this.dimension = taskDimension;
        this.learner = new ContextLearner(LearnerConfig.builder()
                .perceptions(taskDimension + joints - 1).errorMargin(parameters.errorMargin())
                .precisionRange(parameters.precisionRange()).neighborhoodMultiplier(parameters.neighborhoodMultiplier())
                .endogenousWeight(parameters.endogenousWeight()).learningWeight(LearnerConfig.DEFAULT_LEARNING_WEIGHT)
                .seed(parameters.seed()).build().withOptions(options));
        this.goalIndices = new int[taskDimension];
        for (int i = 0; i < taskDimension; i++) {
            goalIndices[i] = i;
        }
        this.perceptions = new double[taskDimension + joints - 1];
    }

    /**
     * A learner restored from its state (a reacher's file), which continues as the saved one would
     * have.
     *
     * @param joints the number of joints n, &ge; 2
     * @param learner the restored learner: d + n − 1 perceptions, one output
     * @throws IllegalArgumentException if n &lt; 2, or the learner has not one output and at least n
     *     perceptions
     */
    InverseLearner(int joints, ContextLearner learner) {
        Objects.requireNonNull(learner, "learner");
        if (joints < 2) {
            throw new IllegalArgumentException("joints must be >= 2 for an inverse model (the last angle is the"
                    + " oracle), got " + joints);
        }
        int taskDimension = learner.perceptions() - (joints - 1);
        if (taskDimension < 1 || learner.outputs() != 1) {
            throw new IllegalArgumentException("an inverse learner of " + joints + " joints needs d + " + (joints - 1)
                    + " perceptions (d >= 1) and 1 output, got " + learner.perceptions() + " and " + learner.outputs());
        }
        this.joints = joints;
        this.dimension = taskDimension;
        this.learner = learner;
        this.goalIndices = new int[taskDimension];
        for (int i = 0; i < taskDimension; i++) {
            goalIndices[i] = i;
        }
        this.perceptions = new double[taskDimension + joints - 1];
    }

    /** {@return the number of joints n} */
    public int joints() {
        return joints;
    }

    /** {@return the number of task coordinates d} */
    public int taskDimension() {
        return dimension;
    }

    /** @return the learner's complete state, for its file */
    io.github.cnl.core.LearnerState exportState() {
        return learner.exportState();
    }

    /** Learns the situation: one learning cycle. */
    @Override
    public void learn(double[] posture, double[] position) {
        Vectors.check(posture, joints, "posture");
        Vectors.check(position, dimension, "position");
        System.arraycopy(position, 0, perceptions, 0, dimension);
        for (int k = 0; k < joints - 1; k++) {
            perceptions[dimension + k] = UNIT.toUnit(Angles.wrap(posture[k]));
        }
        learner.learn(perceptions, UNIT.toUnit(Angles.wrap(posture[joints - 1])));
    }

    /**
     * The paper's exploitation: the goal as sub-perceptions, θ<sub>1</sub>..θ<sub>n−1</sub> from
     * the centres of the answering context, θ<sub>n</sub> from its prediction.
     *
     * @param goal d finite coordinates (not modified)
     * @return the posture, radians
     * @throws IllegalArgumentException if the goal is malformed
     * @throws IllegalStateException if nothing was learnt yet
     */
    public double[] solve(double[] goal) {
        Vectors.check(goal, dimension, "goal");
        Exploitation e = learner.exploit(goalIndices, goal);
        double[] posture = new double[joints];
        for (int k = 0; k < joints - 1; k++) {
            posture[k] = UNIT.toRadians(e.perception(dimension + k));
        }
        posture[joints - 1] = UNIT.toRadians(e.prediction());
        return posture;
    }

    /** {@return the learner's configuration} */
    public LearnerConfig config() {
        return learner.config();
    }

    /** {@return the learner's counters} */
    public LearnerStatistics statistics() {
        return learner.statistics();
    }

    /** {@return a snapshot of the learner's contexts and counters} */
    public LearnerSnapshot snapshot() {
        return learner.snapshot();
    }
}
