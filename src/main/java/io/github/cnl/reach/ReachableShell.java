package io.github.cnl.reach;

import io.github.cnl.tasks.arm.PlanarArm;
import io.github.cnl.tasks.arm.ReachableZone;

/**
 * The points of a d-dimensional task space whose distance from the base (the origin) lies between
 * an inner and an outer radius: the annulus of a planar arm, a ball or a spherical shell for an
 * arm in space. It says whether a goal can be reached, gives the nearest point that can, and the
 * diameter that normalises goal errors. Immutable.
 */
public final class ReachableShell implements ReachableSet {

    /** Relative tolerance of {@link #contains}, so that rounding keeps border points in. */
    private static final double TOLERANCE = 1e-12;

    private final int dimension;
    private final double inner;
    private final double outer;

    /**
     * The shell between two spheres centred on the origin.
     *
     * @param dimension the number of coordinates d, &ge; 1
     * @param innerRadius the inner radius, finite, in [0, outerRadius]
     * @param outerRadius the outer radius, finite and &gt; 0
     * @throws IllegalArgumentException if a value is out of range
     */
    public ReachableShell(int dimension, double innerRadius, double outerRadius) {
        if (dimension < 1) {
            throw new IllegalArgumentException("dimension must be >= 1, got " + dimension);
        }
        if (!(outerRadius > 0) || !Double.isFinite(outerRadius)) {
            throw new IllegalArgumentException("outerRadius must be finite and > 0, got " + outerRadius);
        }
        if (!(innerRadius >= 0 && innerRadius <= outerRadius)) {
            throw new IllegalArgumentException(
                    "innerRadius must be in [0, outerRadius = " + outerRadius + "], got " + innerRadius);
        }
        this.dimension = dimension;
        this.inner = innerRadius;
        this.outer = outerRadius;
    }

    /**
     * {@return the shell of its {@link PlanarArm#reachableZone()}, in two dimensions}
     *
     * @param arm a planar arm
     */
    public static ReachableShell of(PlanarArm arm) {
        ReachableZone zone = arm.reachableZone();
        return new ReachableShell(2, zone.innerRadius(), zone.outerRadius());
    }

    /** @return the number of coordinates d */
    @Override
    public int dimension() {
        return dimension;
    }

    /** {@return the inner radius} */
    public double innerRadius() {
        return inner;
    }

    /** {@return the outer radius} */
    public double outerRadius() {
        return outer;
    }

    /** @return the diameter 2 × outer radius, the normaliser of the goal error */
    @Override
    public double diameter() {
        return 2 * outer;
    }

    /**
     * @param point d finite coordinates (not modified)
     * @return whether the point lies in the shell, borders included (to a relative 1e-12)
     * @throws IllegalArgumentException if the point is malformed
     */
    @Override
    public boolean contains(double[] point) {
        Vectors.check(point, dimension, "point");
        double r = Vectors.norm(point);
        double slack = TOLERANCE * outer;
        return r >= inner - slack && r <= outer + slack;
    }

    /**
     * The point of the shell nearest to a point: the point itself when it lies in the shell, else
     * its radial projection on the nearer border (for the centre of a hollow shell, the point at the
     * inner radius along the first axis).
     *
     * @param point d finite coordinates (not modified)
     * @return a new array, the nearest reachable point
     * @throws IllegalArgumentException if the point is malformed
     */
    @Override
    public double[] nearest(double[] point) {
        if (contains(point)) {
            return point.clone();
        }
        double r = Vectors.norm(point);
        double target = r > outer ? outer : inner;
        double[] p = new double[dimension];
        if (r == 0) {
            p[0] = target;
            return p;
        }
        for (int i = 0; i < dimension; i++) {
            p[i] = point[i] * (target / r);
        }
        return p;
    }

    @Override
    public String toString() {
        return "ReachableShell[dimension=" + dimension + ", innerRadius=" + inner + ", outerRadius=" + outer + "]";
    }
}
