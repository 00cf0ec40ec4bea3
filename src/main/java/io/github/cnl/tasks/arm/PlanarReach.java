package io.github.cnl.tasks.arm;

import java.util.Objects;
import java.util.random.RandomGenerator;

/**
 * The reachable zone of a planar arm as a {@link ReachableRegion}, with the way its goals are drawn.
 *
 * @param zone the disk or annulus the end effector reaches
 * @param sampling how goals are drawn in it
 */
record PlanarReach(ReachableZone zone, GoalSampling sampling) implements ReachableRegion {

    /**
     * Requires both components.
     *
     * @param zone the disk or annulus the end effector reaches
     * @param sampling how goals are drawn in it
     */
    public PlanarReach {
        Objects.requireNonNull(zone, "zone");
        Objects.requireNonNull(sampling, "sampling");
    }

    @Override
    public int dimension() {
        return 2;
    }

    @Override
    public boolean contains(double[] point) {
        if (point == null || point.length != 2 || !Double.isFinite(point[0]) || !Double.isFinite(point[1])) {
            return false;
        }
        return zone.contains(new Point2(point[0], point[1]));
    }

    @Override
    public double diameter() {
        return zone.diameter();
    }

    /** Draws as {@link ReachableZone#sample}: two doubles, the polar angle first. */
    @Override
    public double[] sample(RandomGenerator rng) {
        Point2 p = zone.sample(sampling, rng);
        return new double[] {p.x(), p.y()};
    }
}
