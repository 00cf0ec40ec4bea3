package io.github.cnl.tasks.arm;

/** How goals are drawn in a {@link ReachableZone}. */
public enum GoalSampling {
    /** Uniformly over the area of the zone (the default of the study). */
    AREA,
    /**
     * Uniform polar angle and uniform radius between the inner and outer radii, which crowds goals
     * near the base (the original implementation's protocol).
     */
    RADIUS
}
