package io.github.cnl.studies;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.experiment.Cell;
import io.github.cnl.tasks.Episode;
import io.github.cnl.tasks.VectorSource;
import io.github.cnl.tasks.arm.ArmKinematics;
import io.github.cnl.tasks.arm.GoalError;
import io.github.cnl.tasks.arm.KinematicDampedLeastSquares;
import io.github.cnl.tasks.arm.KinematicTask;
import io.github.cnl.tasks.arm.PlanarArm;
import io.github.cnl.tasks.arm.Point2;
import java.util.Objects;
import java.util.function.UnaryOperator;

/**
 * The data of one episode of a comparison, the same for every {@link AnswerMethod}: the arm, the
 * training postures with their end points and the goals, as {@code double[]} of the arm's joints and
 * task dimensions, drawn from the episode's seed by the streams every study uses (the postures from
 * {@code derive(seed, 1)}, the goals from {@code derive(seed, 2)}): for the planar arm those of
 * {@link ComparisonEpisode}, for another task those of {@link Episode}. A goal's error is the
 * distance from the goal to the end point of the posture answered over the reach's diameter.
 */
public final class AnswerData {

    private static final double NANOS_PER_MILLI = 1e6;

    private final long seed;
    private final ArmKinematics arm;
    private final double[][] postures;
    private final double[][] ends;
    private final double[][] goals;
    private final ComparisonEpisode planar;
    private final KinematicTask task;

    private AnswerData(long seed, ArmKinematics arm, double[][] postures, double[][] ends, double[][] goals,
            ComparisonEpisode planar, KinematicTask task) {
        this.seed = seed;
        this.arm = arm;
        this.postures = postures;
        this.ends = ends;
        this.goals = goals;
        this.planar = planar;
        this.task = task;
    }

    /**
     * The data of a comparison's or a sweep's cell: its arm ({@link ArmAxes#TASK}, {@link ArmAxes#JOINTS},
     * {@link ArmAxes#ARM_LENGTH}, the robot), {@link ArmAxes#TRAIN} postures and {@link ArmAxes#EXPLOIT}
     * goals; an {@link ExploitationMethod} of one's own may learn and answer them.
     *
     * @param cell a comparison's or a sweep's cell
     * @param seed the episode's seed
     * @return the data
     * @throws IllegalArgumentException if the cell does not make a task
     */
    public static AnswerData of(Cell cell, long seed) {
        if (cell.get(ArmAxes.TASK) == ArmTaskKind.PLANAR) {
            ComparisonEpisode e = ComparisonEpisode.of(cell, seed);
            PlanarArm arm = e.arm();
            double[][] postures = new double[e.training().size()][];
            double[][] ends = new double[postures.length][];
            for (int i = 0; i < postures.length; i++) {
                postures[i] = e.training().posture(i);
                Point2 end = e.training().endPoint(i);
                ends[i] = new double[] {end.x(), end.y()};
            }
            double[][] goals = new double[e.goals().size()][];
            for (int g = 0; g < goals.length; g++) {
                goals[g] = new double[] {e.goals().get(g).x(), e.goals().get(g).y()};
            }
            return new AnswerData(seed, arm, postures, ends, goals, e, null);
        }
        KinematicTask task = ArmStudies.kinematicTask(cell);
        ArmKinematics arm = task.arm();
        VectorSource exploration = task.exploration(new SeededRandom(SeededRandom.derive(seed,
                Episode.EXPLORATION_STREAM)));
        double[][] postures = new double[cell.get(ArmAxes.TRAIN)][];
        double[][] ends = new double[postures.length][];
        for (int i = 0; i < postures.length; i++) {
            postures[i] = exploration.next();
            ends[i] = arm.position(postures[i]);
        }
        VectorSource goalSource = task.goals(new SeededRandom(SeededRandom.derive(seed, Episode.GOAL_STREAM)));
        double[][] goals = new double[cell.get(ArmAxes.EXPLOIT)][];
        for (int g = 0; g < goals.length; g++) {
            goals[g] = goalSource.next();
        }
        return new AnswerData(seed, arm, postures, ends, goals, null, task);
    }

    /** {@return the episode's seed: a method with randomness of its own derives its streams from it} */
    public long seed() {
        return seed;
    }

    /** {@return the arm whose postures are learnt and whose goals are answered} */
    public ArmKinematics arm() {
        return arm;
    }

    /** {@return the number of training postures, at least 1} */
    public int size() {
        return postures.length;
    }

    /**
     * {@return a copy of training posture {@code i}, in training order}
     *
     * @param i an index in {@code [0, size())}
     */
    public double[] posture(int i) {
        return postures[i].clone();
    }

    /**
     * {@return a copy of the end point of training posture {@code i}, of the arm's task dimensions}
     *
     * @param i an index in {@code [0, size())}
     */
    public double[] endPoint(int i) {
        return ends[i].clone();
    }

    /** {@return the number of goals, at least 1} */
    public int goalCount() {
        return goals.length;
    }

    /**
     * {@return a copy of goal {@code g}, of the arm's task dimensions}
     *
     * @param g an index in {@code [0, goalCount())}
     */
    public double[] goal(int g) {
        return goals[g].clone();
    }

    /**
     * {@return the error of a posture answered to goal {@code g}: the distance from the goal to the
     *     posture's end point over the reach's diameter}
     *
     * @param g an index in {@code [0, goalCount())}
     * @param posture a posture of the arm's joints
     * @throws IllegalArgumentException if the posture does not have the arm's joints
     */
    public double error(int g, double[] posture) {
        Objects.requireNonNull(posture, "posture");
        if (posture.length != arm.joints()) {
            throw new IllegalArgumentException("posture must have " + arm.joints() + " angles, got "
                    + posture.length);
        }
        if (planar != null) {
            PlanarArm a = planar.arm();
            return GoalError.normalized(planar.goals().get(g), a.endEffector(posture), a.reachableZone());
        }
        return KinematicDampedLeastSquares.distance(goals[g], arm.position(posture)) / task.errorScale();
    }

    /** {@return the planar arm's episode, or null for another task} */
    ComparisonEpisode planar() {
        return planar;
    }

    /** {@return the task of an arm that is not the planar one, or null for the planar arm} */
    KinematicTask task() {
        return task;
    }

    /** {@return the training postures themselves, not to be changed} */
    double[][] postures() {
        return postures;
    }

    /** {@return the training end points themselves, not to be changed} */
    double[][] ends() {
        return ends;
    }

    /** {@return the goals themselves, not to be changed} */
    double[][] goals() {
        return goals;
    }

    /**
     * {@return every goal answered by {@code solver}, its error, and the mean time of an answer}
     *
     * @param solver the posture answered to a goal (the goal is not to be changed)
     * @param trainSeconds the wall time the method's training took
     */
    AnsweredGoals answerEach(UnaryOperator<double[]> solver, double trainSeconds) {
        double[] errors = new double[goals.length];
        long queryNanos = 0;
        for (int g = 0; g < errors.length; g++) {
            long q0 = System.nanoTime();
            double[] posture = solver.apply(goals[g]);
            queryNanos += System.nanoTime() - q0;
            errors[g] = error(g, posture);
        }
        return new AnsweredGoals(errors, trainSeconds, queryNanos / NANOS_PER_MILLI / errors.length);
    }

    /** {@return the task's 2L in metres for a robot's chain, NaN for a task in length units} */
    public double metresPerShare() {
        return planar != null ? Double.NaN : ArmStudies.metresPerShare(task);
    }
}
