package io.github.cnl.studies;

/**
 * The arm a study learns, the values of {@link ArmAxes#TASK}: the paper's planar arm, the 3-D arm
 * of {@link io.github.cnl.tasks.arm.SpatialArm} (yaw, pitch, yaw, ... joints, goals uniform in its
 * reachable volume), or a robot's kinematic chain read from its URDF description
 * ({@link ArmAxes#URDF}, {@link ArmAxes#TIP}).
 */
public enum ArmTaskKind {
    /** The planar arm of equal segments (paper §4), goals in its reachable disk. */
    PLANAR,
    /** The spatial arm of equal segments, at least 3 joints, goals uniform in its reachable volume. */
    SPATIAL,
    /**
     * A robot's chain from its URDF description ({@link io.github.cnl.tasks.chain.ChainTask}),
     * postures uniform within its joint limits, goals where fresh such postures put its tip.
     */
    URDF
}
