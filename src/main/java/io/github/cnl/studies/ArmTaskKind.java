package io.github.cnl.studies;

/**
 * The arm a study learns, the values of {@link ArmAxes#TASK}: the paper's planar arm, or the 3-D
 * arm of {@link io.github.cnl.tasks.arm.SpatialArm} (yaw, pitch, yaw, ... joints, goals uniform in
 * its reachable volume).
 */
public enum ArmTaskKind {
    /** The planar arm of equal segments (paper §4), goals in its reachable disk. */
    PLANAR,
    /** The spatial arm of equal segments, at least 3 joints, goals uniform in its reachable volume. */
    SPATIAL
}
