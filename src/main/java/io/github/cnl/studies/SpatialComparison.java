package io.github.cnl.studies;

import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.SeededRandom;
import io.github.cnl.experiment.Cell;
import io.github.cnl.experiment.Measures;
import io.github.cnl.reach.ClosedLoop;
import io.github.cnl.reach.ReachableSet;
import io.github.cnl.reach.Reacher;
import io.github.cnl.tasks.Experience;
import io.github.cnl.tasks.ExperienceOutcome;
import io.github.cnl.tasks.ExperienceTrace;
import io.github.cnl.tasks.Protocol;
import io.github.cnl.tasks.VectorSource;
import io.github.cnl.tasks.arm.ArmKinematics;
import io.github.cnl.tasks.arm.KinematicTask;
import java.util.Objects;

/**
 * One experience of a comparison on the spatial arm ({@code --task spatial}): every method sees the
 * postures and goals of the experience's seed, drawn as {@link Experience} draws them (the
 * exploration from {@code derive(seed, 1)}, the goals from {@code derive(seed, 2)}). The learners
 * are that {@link Experience} itself (the paper's exploitation, open loop); nearest neighbour
 * answers the posture of the training end point nearest to the goal (a plain scan, the earliest on
 * a tie); damped least squares starts from that posture and searches on the exact model
 * ({@link KinematicDampedLeastSquares}); the Jacobian methods learn the same postures in a
 * {@link Reacher} (the forward model seeded as {@link ReachingInverseModel}'s) and answer by the open
 * loop ({@code jacobian}) or by the closed loop of {@link ArmAxes#ATTEMPTS} executions, each
 * learnt ({@code closed-loop}: the best executed posture). Errors are distances to the goal over the
 * reach diameter.
 */
final class SpatialComparison {

    private static final double NANOS_PER_MILLI = 1e6;
    private static final double NANOS_PER_SECOND = 1e9;

    private SpatialComparison() {
    }

    /**
     * @param cell a comparison cell whose task is spatial
     * @param seed the experience's seed
     * @return the comparison's metrics for the cell's method
     * @throws IllegalArgumentException if the cell does not make a spatial arm task
     */
    static Measures evaluate(Cell cell, long seed) {
        KinematicTask task = ArmStudies.kinematicTask(cell);
        ComparisonMethod method = cell.get(ArmAxes.METHOD);
        return switch (method) {
            case LEARNER_WITHOUT_COOPERATION -> learner(cell, task, seed, 0);
            case LEARNER_BEST_NEIGHBORHOOD -> learner(cell, task, seed,
                    cell.get(ArmAxes.BEST_NEIGHBORHOOD).of(task.arm().joints()));
            case NEAREST_NEIGHBOUR, DAMPED_LEAST_SQUARES -> baseline(cell, task, seed,
                    method == ComparisonMethod.DAMPED_LEAST_SQUARES);
            case JACOBIAN -> reaching(cell, task, seed, 0);
            case CLOSED_LOOP -> reaching(cell, task, seed, cell.get(ArmAxes.ATTEMPTS));
        };
    }

    /**
     * @param cell a cell with the learner's values
     * @param task the spatial task
     * @param neighborhood the learner's k_N
     * @return the learner's configuration (its seed is set by {@link Experience})
     */
    static LearnerConfig learnerConfig(Cell cell, KinematicTask task, double neighborhood) {
        return ArmStudies.withOptions(LearnerConfig.builder().perceptions(task.perceptions())
                .errorMargin(ArmStudies.errorMargin(cell, task)).precisionRange(cell.get(ArmAxes.PRECISION))
                .neighborhoodMultiplier(neighborhood).endogenousWeight(cell.get(ArmAxes.ENDOGENOUS_WEIGHT))
                .learningWeight(LearnerConfig.DEFAULT_LEARNING_WEIGHT).build(), cell);
    }

    private static Measures learner(Cell cell, KinematicTask task, long seed, double neighborhood) {
        int goals = cell.get(ArmAxes.EXPLOIT);
        ExperienceTrace trace = new Experience(learnerConfig(cell, task, neighborhood), task,
                new Protocol(cell.get(ArmAxes.TRAIN), goals, 1), seed).trace();
        ExperienceOutcome o = trace.outcome();
        return ComparisonExperience.measures(trace.errors(), ArmStudies.metresPerShare(task), o.learningSeconds(),
                o.exploitationSeconds() * 1e3 / goals);
    }

    private static Measures baseline(Cell cell, KinematicTask task, long seed, boolean refine) {
        ArmKinematics arm = task.arm();
        int n = cell.get(ArmAxes.TRAIN);
        VectorSource exploration = task.exploration(new SeededRandom(SeededRandom.derive(seed,
                Experience.EXPLORATION_STREAM)));
        double[][] postures = new double[n][];
        double[][] ends = new double[n][];
        long t0 = System.nanoTime();
        for (int i = 0; i < n; i++) {
            postures[i] = exploration.next();
            ends[i] = arm.position(postures[i]);
        }
        long t1 = System.nanoTime();
        double diameter = task.errorScale();
        KinematicDampedLeastSquares dls = new KinematicDampedLeastSquares(arm, diameter);
        VectorSource goalSource = task.goals(new SeededRandom(SeededRandom.derive(seed, Experience.GOAL_STREAM)));
        double[] errors = new double[cell.get(ArmAxes.EXPLOIT)];
        long queryNanos = 0;
        for (int g = 0; g < errors.length; g++) {
            double[] goal = goalSource.next();
            long q0 = System.nanoTime();
            double[] posture = postures[nearest(ends, goal)];
            if (refine) {
                posture = dls.solve(posture, goal);
            }
            queryNanos += System.nanoTime() - q0;
            errors[g] = KinematicDampedLeastSquares.distance(goal, arm.position(posture)) / diameter;
        }
        return ComparisonExperience.measures(errors, ArmStudies.metresPerShare(task), (t1 - t0) / NANOS_PER_SECOND,
                queryNanos / NANOS_PER_MILLI / errors.length);
    }

    private static Measures reaching(Cell cell, KinematicTask task, long seed, int attempts) {
        ArmKinematics arm = task.arm();
        Reacher reacher = ReachingInverseModel.reacher(arm, ReachingInverseModel.lengthScale(cell, task), attempts,
                seed, cell);
        VectorSource exploration = task.exploration(new SeededRandom(SeededRandom.derive(seed,
                Experience.EXPLORATION_STREAM)));
        long t0 = System.nanoTime();
        for (int i = 0; i < cell.get(ArmAxes.TRAIN); i++) {
            double[] p = exploration.next();
            reacher.learn(p, arm.position(p));
        }
        long t1 = System.nanoTime();
        ClosedLoop loop = attempts == 0 ? null : reacher.closedLoop(arm::position, ReachableSet.of(arm));
        double diameter = task.errorScale();
        VectorSource goalSource = task.goals(new SeededRandom(SeededRandom.derive(seed, Experience.GOAL_STREAM)));
        double[] errors = new double[cell.get(ArmAxes.EXPLOIT)];
        long queryNanos = 0;
        for (int g = 0; g < errors.length; g++) {
            double[] goal = goalSource.next();
            long q0 = System.nanoTime();
            double[] posture = loop == null ? reacher.openLoop().solve(goal) : loop.reach(goal).posture();
            queryNanos += System.nanoTime() - q0;
            errors[g] = KinematicDampedLeastSquares.distance(goal, arm.position(posture)) / diameter;
        }
        return ComparisonExperience.measures(errors, ArmStudies.metresPerShare(task), (t1 - t0) / NANOS_PER_SECOND,
                queryNanos / NANOS_PER_MILLI / errors.length);
    }

    /** @return the index of the point nearest to the goal, the smallest on a tie */
    static int nearest(double[][] points, double[] goal) {
        Objects.requireNonNull(goal, "goal");
        int best = -1;
        double bestSquare = Double.POSITIVE_INFINITY;
        for (int i = 0; i < points.length; i++) {
            double s = 0;
            for (int c = 0; c < goal.length; c++) {
                double t = points[i][c] - goal[c];
                s += t * t;
            }
            if (s < bestSquare) {
                bestSquare = s;
                best = i;
            }
        }
        return best;
    }
}
