package io.github.cnl.studies;

import io.github.cnl.experiment.Cell;
import io.github.cnl.tasks.arm.KinematicDampedLeastSquares;
import io.github.cnl.tasks.arm.NearestNeighborInverseModel;
import java.util.Objects;

/**
 * The posture of the training end point nearest to the goal (a plain scan, the earliest on a tie):
 * data only. On the planar arm {@link NearestNeighborInverseModel}.
 */
final class NearestNeighborMethod implements AnswerMethod {

    private static final double NANOS_PER_MILLI = 1e6;

    @Override
    public String name() {
        return NearestNeighborInverseModel.NAME;
    }

    @Override
    public AnsweredGoals evaluate(Cell cell, AnswerData data) {
        return data.planar() != null ? data.planar().answer(new NearestNeighborInverseModel()) : answer(data, null);
    }

    /**
     * Answers every goal of an arm that is not the planar one by the nearest training posture, refined
     * or not; its learning is nothing (0 s): the data is the model.
     *
     * @param data the episode's data, of a task that is not the planar arm
     * @param refine searches from the nearest posture on the exact model, or null to answer it as it is
     * @return the errors and times
     */
    static AnsweredGoals answer(AnswerData data, KinematicDampedLeastSquares refine) {
        double[][] postures = data.postures();
        double[][] ends = data.ends();
        double[][] goals = data.goals();
        double[] errors = new double[goals.length];
        long queryNanos = 0;
        for (int g = 0; g < errors.length; g++) {
            double[] goal = goals[g];
            long q0 = System.nanoTime();
            double[] posture = postures[nearest(ends, goal)];
            if (refine != null) {
                posture = refine.solve(posture, goal);
            }
            queryNanos += System.nanoTime() - q0;
            errors[g] = data.error(g, posture);
        }
        return new AnsweredGoals(errors, 0, queryNanos / NANOS_PER_MILLI / errors.length);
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
