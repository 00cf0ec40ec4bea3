package io.github.cnl.studies;

import io.github.cnl.experiment.Cell;
import io.github.cnl.tasks.arm.DampedLeastSquaresInverseModel;
import io.github.cnl.tasks.arm.KinematicDampedLeastSquares;

/**
 * Damped least squares on the exact kinematics, from the nearest training posture: data and the
 * arm's model, the error floor. On the planar arm {@link DampedLeastSquaresInverseModel}, on another
 * arm {@link KinematicDampedLeastSquares}.
 */
final class DampedLeastSquaresMethod implements AnswerMethod {

    @Override
    public String name() {
        return DampedLeastSquaresInverseModel.NAME;
    }

    @Override
    public AnsweredGoals evaluate(Cell cell, AnswerData data) {
        if (data.planar() != null) {
            return data.planar().answer(new DampedLeastSquaresInverseModel(data.planar().arm()));
        }
        return NearestNeighborMethod.answer(data, new KinematicDampedLeastSquares(data.arm(),
                data.task().errorScale()));
    }
}
