package io.github.cnl.reach;

/**
 * Where an executed posture lands: the real arm, for a robot. In the studies the arm's forward
 * kinematics plays it ({@code arm::position}); the closed loop uses nothing else of the arm.
 */
@FunctionalInterface
public interface World {

    /**
     * Executes a posture and observes the end effector.
     *
     * @param posture n finite joint angles in radians (not modified)
     * @return the observed position, d coordinates
     */
    double[] execute(double[] posture);
}
