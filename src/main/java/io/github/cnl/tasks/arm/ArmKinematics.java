package io.github.cnl.tasks.arm;

/**
 * The forward kinematics of an arm of revolute joints: where its end effector is for a posture, and
 * how that position moves with each joint. Implemented by {@link PlanarArm} (task space (x, y)) and
 * by the spatial arm (task space (x, y, z)); the reaching methods work with either.
 */
public interface ArmKinematics {

    /** @return the number of joints n &ge; 1 */
    int joints();

    /** @return the dimension d of the task space: 2 for a planar arm, 3 for a spatial one */
    int taskDimension();

    /** @return the sum of the segment lengths */
    double totalLength();

    /**
     * The forward kinematic model.
     *
     * @param posture the joint angles θ<sub>1</sub>..θ<sub>n</sub> in radians, finite (not modified)
     * @return the position of the end effector, {@link #taskDimension()} coordinates
     * @throws IllegalArgumentException if there are not {@link #joints()} angles or one is not finite
     */
    double[] position(double[] posture);

    /**
     * The exact Jacobian of {@link #position} at a posture: row i, column j is ∂x<sub>i</sub>/∂θ<sub>j</sub>.
     *
     * @param posture the joint angles in radians, finite (not modified)
     * @return a new d × n matrix
     * @throws IllegalArgumentException if there are not {@link #joints()} angles or one is not finite
     */
    double[][] jacobian(double[] posture);
}
