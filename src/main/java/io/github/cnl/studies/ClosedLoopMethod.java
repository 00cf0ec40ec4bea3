package io.github.cnl.studies;

import io.github.cnl.experiment.Cell;

/**
 * The closed loop on the forward model of {@link JacobianMethod}: {@link ArmAxes#ATTEMPTS} executions
 * per goal, each learnt; the answer is the best executed posture.
 */
final class ClosedLoopMethod implements AnswerMethod {

    @Override
    public String name() {
        return "closed-loop";
    }

    @Override
    public String neighborhood(Cell cell) {
        return ReachingInverseModel.forwardNeighborhood(cell);
    }

    @Override
    public boolean executes() {
        return true;
    }

    @Override
    public AnsweredGoals evaluate(Cell cell, AnswerData data) {
        return JacobianMethod.answer(name(), cell, data, cell.get(ArmAxes.ATTEMPTS));
    }
}
