package io.github.cnl.studies;

import io.github.cnl.experiment.Cell;
import io.github.cnl.reach.ClosedLoop;
import io.github.cnl.reach.ReachableSet;
import io.github.cnl.reach.Reacher;
import io.github.cnl.tasks.arm.ArmKinematics;

/**
 * The open loop on local Jacobians of a forward model learnt by context agents ({@link Reacher},
 * seeded as {@link ReachingInverseModel}'s): damped least squares on the learnt model; executes nothing.
 */
final class JacobianMethod implements AnswerMethod {

    private static final double NANOS_PER_SECOND = 1e9;

    @Override
    public String name() {
        return "jacobian";
    }

    @Override
    public String neighborhood(Cell cell) {
        return ReachingInverseModel.forwardNeighborhood(cell);
    }

    @Override
    public AnsweredGoals evaluate(Cell cell, AnswerData data) {
        return answer(name(), cell, data, 0);
    }

    /**
     * Learns the postures in a reacher and answers every goal by its open loop or its closed loop.
     *
     * @param name the method's name
     * @param cell the comparison's cell, whose learner options the forward model's learner takes
     * @param data the episode's data
     * @param attempts 0 for the open loop, else the closed loop's executions per goal, each learnt (the
     *     answer is the best executed posture)
     * @return the errors and times
     */
    static AnsweredGoals answer(String name, Cell cell, AnswerData data, int attempts) {
        if (data.planar() != null) {
            return data.planar().answer(new ReachingInverseModel(name, data.planar().arm(), attempts, data.seed(),
                    cell));
        }
        ArmKinematics arm = data.arm();
        Reacher reacher = ReachingInverseModel.reacher(arm, ReachingInverseModel.lengthScale(cell, data.task()),
                attempts, data.seed(), cell);
        double[][] postures = data.postures();
        double[][] ends = data.ends();
        long t0 = System.nanoTime();
        for (int i = 0; i < postures.length; i++) {
            reacher.learn(postures[i], ends[i]);
        }
        long t1 = System.nanoTime();
        ClosedLoop loop = attempts == 0 ? null : reacher.closedLoop(arm::position, ReachableSet.of(arm));
        return data.answerEach(goal -> loop == null ? reacher.openLoop().solve(goal) : loop.reach(goal).posture(),
                (t1 - t0) / NANOS_PER_SECOND);
    }
}
