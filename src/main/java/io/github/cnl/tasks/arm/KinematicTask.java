package io.github.cnl.tasks.arm;

import io.github.cnl.tasks.LearningTask;

/**
 * A learning task whose samples are postures of an arm and whose goals are positions of its end
 * effector: the arms of equal segments ({@link ArmTask}) and the kinematic chains of robots read from
 * their descriptions ({@code io.github.cnl.tasks.chain.ChainTask}). Its exploration draws postures
 * in the {@link #arm()}'s units (radians, metres for a prismatic joint), within its
 * {@link ArmKinematics#limits() limits} where it has some, and its goals are positions the arm can
 * reach. The methods that answer a goal from what was learnt (the comparisons, the reaching methods)
 * need nothing else of a task.
 */
public interface KinematicTask extends LearningTask {

    /** {@return the arm's forward kinematics and exact Jacobian} */
    ArmKinematics arm();

    /**
     * {@return the length the goal error is a share of: the diameter 2L of the reach, L the
     * {@link ArmKinematics#totalLength()}}
     */
    default double errorScale() {
        return 2 * arm().totalLength();
    }

    /**
     * {@return whether the arm's lengths are in metres (a robot's description), so that its errors can
     * be told in millimetres; the arms of equal segments are in length units, false}
     */
    boolean lengthsInMetres();

    /** {@return the unit of the angles the learner sees and answers (a prismatic joint's metres as they are)} */
    AngleUnit unit();
}
