package io.github.cnl.reach;

import io.github.cnl.tasks.arm.ArmKinematics;
import java.util.Objects;

/**
 * The arm's own Jacobian ({@link ArmKinematics#jacobian}), with a support of 0 (no error is
 * expected of it): what a perfect forward model would give. It lets a test check the reaching loop apart from learning.
 */
public final class ExactJacobian implements JacobianProvider {

    private final ArmKinematics arm;

    /**
     * The exact Jacobian of an arm.
     *
     * @param arm the arm whose Jacobian to give
     */
    public ExactJacobian(ArmKinematics arm) {
        this.arm = Objects.requireNonNull(arm, "arm");
    }

    @Override
    public int joints() {
        return arm.joints();
    }

    @Override
    public int taskDimension() {
        return arm.taskDimension();
    }

    @Override
    public LocalJacobian at(double[] posture) {
        Vectors.check(posture, arm.joints(), "posture");
        return new LocalJacobian(arm.jacobian(posture), 0);
    }
}
