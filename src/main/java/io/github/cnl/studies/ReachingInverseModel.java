package io.github.cnl.studies;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.experiment.Cell;
import io.github.cnl.reach.ClosedLoop;
import io.github.cnl.reach.ForwardModel;
import io.github.cnl.reach.ReachSettings;
import io.github.cnl.reach.ReachableShell;
import io.github.cnl.reach.Reacher;
import io.github.cnl.tasks.arm.InverseModel;
import io.github.cnl.tasks.arm.PlanarArm;
import io.github.cnl.tasks.arm.Point2;
import io.github.cnl.tasks.arm.TrainingSet;
import java.util.Objects;

/**
 * A comparison's method that reaches through learnt Jacobians ({@link Reacher}): the forward model's
 * learner seeded from stream {@value JacobianSweepExperience#FORWARD_STREAM} of the experience seed;
 * with 0 attempts it answers by the open loop and executes nothing, with A &ge; 1 it runs the closed
 * loop (each execution learnt) and answers the best executed posture. Not thread-safe.
 */
final class ReachingInverseModel implements InverseModel {

    private final String name;
    private final PlanarArm arm;
    private final int attempts;
    private final Reacher reacher;
    private ClosedLoop loop;

    /**
     * @param name the method's name
     * @param arm the arm
     * @param attempts 0 for the open loop, else the closed loop's executions per goal
     * @param experienceSeed the experience's seed
     * @param cell the comparison's cell, whose learner options the forward model's learner takes
     * @throws IllegalArgumentException if attempts is negative
     */
    ReachingInverseModel(String name, PlanarArm arm, int attempts, long experienceSeed, Cell cell) {
        if (attempts < 0) {
            throw new IllegalArgumentException("attempts must be >= 0, got " + attempts);
        }
        this.name = Objects.requireNonNull(name, "name");
        this.arm = Objects.requireNonNull(arm, "arm");
        this.attempts = attempts;
        this.reacher = reacher(arm.joints(), 2, attempts, experienceSeed, cell);
    }

    /**
     * The reacher of a comparison's Jacobian methods, planar or spatial.
     *
     * @param joints the arm's joints n
     * @param taskDimension its task coordinates d
     * @param attempts 0 for the open loop, else the closed loop's executions per goal
     * @param experienceSeed the experience's seed
     * @param cell the comparison's cell: its {@link ArmAxes#UPDATE_WEIGHTING} and
     *     {@link ArmAxes#NEIGHBORHOOD_CAP} are the forward model's learner's
     * @return a reacher whose forward model is seeded from stream
     *     {@value JacobianSweepExperience#FORWARD_STREAM} of the experience seed, with the default
     *     reach settings and max(1, attempts) attempts
     */
    static Reacher reacher(int joints, int taskDimension, int attempts, long experienceSeed, Cell cell) {
        return builder(joints, taskDimension, experienceSeed, cell)
                .reach(ReachSettings.builder().attempts(Math.max(1, attempts)).build()).build();
    }

    /**
     * @param joints the arm's joints n
     * @param taskDimension its task coordinates d
     * @param experienceSeed the experience's seed
     * @param cell the cell whose {@link ArmAxes#UPDATE_WEIGHTING} and {@link ArmAxes#NEIGHBORHOOD_CAP}
     *     the learners take
     * @return the builder of every Jacobian method's reacher: the forward model seeded from stream
     *     {@value JacobianSweepExperience#FORWARD_STREAM} of the experience seed, the cell's learner
     *     options
     */
    static Reacher.Builder builder(int joints, int taskDimension, long experienceSeed, Cell cell) {
        return Reacher.builder(joints, taskDimension).learnerOptions(config -> ArmStudies.withOptions(config, cell))
                .forwardModel(ForwardModel.Settings.defaults(
                        SeededRandom.derive(experienceSeed, JacobianSweepExperience.FORWARD_STREAM)));
    }

    /** @return the k_N of the comparison's forward model, as {@code compare.csv} writes it */
    static String forwardNeighborhood() {
        return Double.toString(ForwardModel.Settings.defaults(0).neighborhoodMultiplier());
    }

    @Override
    public String name() {
        return name;
    }

    @Override
    public void train(TrainingSet data) {
        for (int i = 0; i < data.size(); i++) {
            double[] p = data.posture(i);
            reacher.learn(p, arm.position(p));
        }
        loop = attempts == 0 ? null : reacher.closedLoop(arm::position, ReachableShell.of(arm));
    }

    @Override
    public double[] solve(Point2 goal) {
        double[] g = {goal.x(), goal.y()};
        return loop == null ? reacher.openLoop().solve(g) : loop.reach(g).posture();
    }
}
