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
        return data.answerEach(goal -> {
            double[] posture = postures[nearest(ends, goal)];
            return refine == null ? posture : refine.solve(posture, goal);
        }, 0);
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
