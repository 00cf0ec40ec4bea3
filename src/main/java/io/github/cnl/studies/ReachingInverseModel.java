package io.github.cnl.studies;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.experiment.Cell;
import io.github.cnl.reach.ClosedLoop;
import io.github.cnl.reach.ForwardModel;
import io.github.cnl.reach.ReachSettings;
import io.github.cnl.reach.ReachableShell;
import io.github.cnl.reach.Reacher;
import io.github.cnl.tasks.arm.ArmKinematics;
import io.github.cnl.tasks.arm.InverseModel;
import io.github.cnl.tasks.arm.KinematicTask;
import io.github.cnl.tasks.arm.PlanarArm;
import io.github.cnl.tasks.arm.Point2;
import io.github.cnl.tasks.arm.TrainingSet;
import java.util.Objects;

/**
 * A comparison's method that reaches through learnt Jacobians ({@link Reacher}): the forward model's
 * learner seeded from stream {@value LearntJacobianExploitation#FORWARD_STREAM} of the episode seed;
 * with 0 attempts it answers by the open loop and executes nothing, with A &ge; 1 it runs the closed
 * loop (each execution learnt) and answers the best executed posture. Not thread-safe.
 */
final class ReachingInverseModel implements InverseModel {

    /** The paper's arm length L, length units: the arm the reaching defaults were chosen on. */
    static final double PAPER_LENGTH = 50;

    private final String name;
    private final PlanarArm arm;
    private final int attempts;
    private final Reacher reacher;
    private ClosedLoop loop;

    /**
     * @param name the method's name
     * @param arm the arm
     * @param lengthScale its length over the paper's {@value #PAPER_LENGTH} length units
     *     ({@link #lengthScale}): the forward model's error margin and the damping scale with it
     * @param attempts 0 for the open loop, else the closed loop's executions per goal
     * @param episodeSeed the episode's seed
     * @param cell the comparison's cell, whose learner options the forward model's learner takes
     * @throws IllegalArgumentException if attempts is negative
     */
    ReachingInverseModel(String name, PlanarArm arm, int attempts, long episodeSeed, Cell cell) {
        if (attempts < 0) {
            throw new IllegalArgumentException("attempts must be >= 0, got " + attempts);
        }
        this.name = Objects.requireNonNull(name, "name");
        this.arm = Objects.requireNonNull(arm, "arm");
        this.attempts = attempts;
        this.reacher = reacher(arm, 1, attempts, episodeSeed, cell);
    }

    /**
     * The reacher of a comparison's Jacobian methods, on any arm: within the arm's joint limits
     * where it has some.
     *
     * @param arm the arm
     * @param attempts 0 for the open loop, else the closed loop's executions per goal
     * @param episodeSeed the episode's seed
     * @param cell the comparison's cell: its {@link ArmAxes#UPDATE_WEIGHTING} and
     *     {@link ArmAxes#NEIGHBORHOOD_CAP} are the forward model's learner's
     * @return a reacher whose forward model is seeded from stream
     *     {@value LearntJacobianExploitation#FORWARD_STREAM} of the episode seed, with the default
     *     reach settings and max(1, attempts) attempts
     */
    static Reacher reacher(ArmKinematics arm, double lengthScale, int attempts, long episodeSeed, Cell cell) {
        Reacher.Builder b = builder(arm, lengthScale, episodeSeed, cell)
                .reach(reachSettings(lengthScale).attempts(Math.max(1, attempts)).build());
        arm.limits().ifPresent(b::limits);
        return b.build();
    }

    /**
     * {@return the reach settings' defaults for an arm {@code lengthScale} times the paper's: the
     *     damping λ scaled, the rest as they are}
     *
     * @param lengthScale the arm's length over {@value #PAPER_LENGTH}
     */
    static ReachSettings.Builder reachSettings(double lengthScale) {
        ReachSettings.Builder b = ReachSettings.builder();
        return lengthScale == 1 ? b : b.damping(ReachSettings.DEFAULT_DAMPING * lengthScale);
    }

    /**
     * {@return how many times the paper's arm the task's arm is long: the cell's arm length over
     *     {@value #PAPER_LENGTH} for the arms of equal segments (1 for the paper's), a robot's chain's
     *     total length (metres) over {@value #PAPER_LENGTH}, so that the defaults tuned on the paper's
     *     arm (the damping, the forward model's error margin, both lengths) keep their share of the reach}
     *
     * @param cell the cell
     * @param task its task
     */
    static double lengthScale(Cell cell, KinematicTask task) {
        return task.lengthsInMetres() ? task.arm().totalLength() / PAPER_LENGTH : cell.get(ArmAxes.ARM_LENGTH)
                / PAPER_LENGTH;
    }

    /**
     * @param arm the arm
     * @param lengthScale its length over {@value #PAPER_LENGTH}
     * @param episodeSeed the episode's seed
     * @param cell the cell whose {@link ArmAxes#UPDATE_WEIGHTING} and {@link ArmAxes#NEIGHBORHOOD_CAP}
     *     the learners take
     * @return the builder of every Jacobian method's reacher: the Jacobians from the cell's
     *     {@link ArmAxes#JACOBIANS}, the forward model (for {@code contexts}) seeded from stream
     *     {@value LearntJacobianExploitation#FORWARD_STREAM} of the episode seed, the cell's learner
     *     options
     */
    static Reacher.Builder builder(ArmKinematics arm, double lengthScale, long episodeSeed, Cell cell) {
        Reacher.Builder b = Reacher.builder(arm.joints(), arm.taskDimension())
                .learnerOptions(config -> ArmStudies.withOptions(config, cell))
                .forwardModel(forwardModel(lengthScale, episodeSeed));
        Reacher.JacobianSource source = cell.get(ArmAxes.JACOBIANS);
        return source == Reacher.JacobianSource.CONTEXTS ? b : b.jacobians(source);
    }

    /**
     * {@return the forward model's settings: the defaults, seeded from stream
     *     {@value LearntJacobianExploitation#FORWARD_STREAM} of the episode seed, the error margin
     *     scaled by {@code lengthScale}}
     *
     * @param lengthScale the arm's length over {@value #PAPER_LENGTH}
     * @param episodeSeed the episode's seed
     */
    static ForwardModel.Settings forwardModel(double lengthScale, long episodeSeed) {
        ForwardModel.Settings d = ForwardModel.Settings.defaults(
                SeededRandom.derive(episodeSeed, LearntJacobianExploitation.FORWARD_STREAM));
        return lengthScale == 1 ? d : new ForwardModel.Settings(d.precisionRange(), d.neighborhoodMultiplier(),
                d.errorMargin() * lengthScale, d.unit(), d.seed());
    }

    /**
     * {@return the k_N of the comparison's forward model, as {@code compare.csv} writes it: empty when
     *     the cell's Jacobians come from no forward model ({@code --jacobians samples} or {@code chain})}
     *
     * @param cell a comparison's cell
     */
    static String forwardNeighborhood(Cell cell) {
        return cell.get(ArmAxes.JACOBIANS) != Reacher.JacobianSource.CONTEXTS ? ""
                : Double.toString(ForwardModel.Settings.defaults(0).neighborhoodMultiplier());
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
