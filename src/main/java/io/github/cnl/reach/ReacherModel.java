package io.github.cnl.reach;

import io.github.cnl.tasks.LearningTask;
import io.github.cnl.tasks.arm.ArmKinematics;
import io.github.cnl.tasks.arm.ArmTask;
import io.github.cnl.tasks.chain.ChainTask;
import java.util.List;
import java.util.Objects;

/**
 * A {@link Reacher} together with the task it learnt (a planar or spatial arm, {@link ArmTask}, or a
 * robot's chain, {@link ChainTask}), as {@link ReacherFile} saves and loads it: the task's forward
 * kinematics is the {@link #world()} a closed loop executes its postures in, in simulation.
 *
 * @param reacher the reacher (mutable; the record holds it, it does not copy it)
 * @param task the task it learnt: an {@link ArmTask} or a {@link ChainTask} of the reacher's joints
 *     and coordinates
 */
public record ReacherModel(Reacher reacher, LearningTask task) {

    /**
     * Checks that the reacher fits the task.
     *
     * @param reacher the reacher (held, not copied)
     * @param task the task it learnt
     * @throws IllegalArgumentException if the task is neither an arm nor a chain, or has other
     *     numbers of joints or coordinates than the reacher
     */
    public ReacherModel {
        Objects.requireNonNull(reacher, "reacher");
        Objects.requireNonNull(task, "task");
        ArmKinematics arm = kinematics(task);
        if (arm.joints() != reacher.joints() || arm.taskDimension() != reacher.taskDimension()) {
            throw new IllegalArgumentException("the reacher has " + reacher.joints() + " joints and "
                    + reacher.taskDimension() + " coordinates, its task " + task.description() + " " + arm.joints()
                    + " and " + arm.taskDimension());
        }
    }

    /** {@return the task's forward kinematics: the arm of an arm task, the chain of a chain task} */
    public ArmKinematics kinematics() {
        return kinematics(task);
    }

    /** {@return the task's forward kinematics as the world of a simulated closed loop} */
    public World world() {
        ArmKinematics arm = kinematics();
        return arm::position;
    }

    /** {@return the task's reachable set ({@link ReachableSet#of})} */
    public ReachableSet reachable() {
        return ReachableSet.of(kinematics());
    }

    /** {@return the names of the joints, in order: theta1..thetaN for an arm, the chain's joints for a chain} */
    public List<String> jointNames() {
        List<String> perceptions = task.perceptionNames();
        List<String> names = new java.util.ArrayList<>(perceptions.subList(reacher.taskDimension(), perceptions.size()));
        names.addAll(task.outputNames());
        return List.copyOf(names);
    }

    /** {@return the names of the task coordinates, in order: x, y[, z]} */
    public List<String> coordinateNames() {
        return task.perceptionNames().subList(0, reacher.taskDimension());
    }

    /**
     * {@return a closed loop of the reacher in simulation: the task's forward kinematics executes every
     * posture, and every execution is learnt}
     *
     * @param settings the loop's settings (attempts, tolerance, damping...), such as
     *     {@code reacher().reachSettings()} with other attempts
     */
    public ClosedLoop closedLoop(ReachSettings settings) {
        return reacher.closedLoop(world(), reachable(), settings);
    }

    private static ArmKinematics kinematics(LearningTask task) {
        if (task instanceof ArmTask arm) {
            return arm.arm();
        }
        if (task instanceof ChainTask chain) {
            return chain.chain();
        }
        throw new IllegalArgumentException("a reacher's task must be an arm (" + ArmTask.PLANAR + ", " + ArmTask.SPATIAL
                + ") or a chain (" + ChainTask.URDF + "), got " + task.description());
    }
}
