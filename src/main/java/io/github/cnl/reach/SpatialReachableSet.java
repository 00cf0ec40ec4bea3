package io.github.cnl.reach;

import io.github.cnl.tasks.arm.SpatialReach;
import java.util.Objects;

/**
 * The volume a {@link io.github.cnl.tasks.arm.SpatialArm} reaches ({@link SpatialReach}), with the
 * nearest reachable point of a goal outside it. Write l for the segment length, R = (n − 1) l,
 * (ρ, z) for a point's distance from the vertical axis and height, and C for the circle of radius l
 * in the plane z = 0 where the first segment ends. The volume is the set of points within R of C:
 * a point p farther than R from C is replaced by the point at R from the point c of C nearest to p,
 * on the segment from c to p (no point of the set is nearer: any point within R of C is at least
 * |p − c| − R from p). With 3 joints the points less than R from every point of C (the inner lemon)
 * are not reached either: such a point is replaced by the nearest point of the lemon's border, the
 * arc (ρ + l)² + z² = R², ρ &ge; 0, of its meridian half-plane (its radial projection from (−l, 0)
 * on that circle, or the arc's end on the axis, (0, ±√(R² − l²)), when that projection falls beyond
 * the axis). Immutable.
 */
final class SpatialReachableSet implements ReachableSet {

    private final SpatialReach reach;
    private final double segment;
    private final double rest;

    private SpatialReachableSet(SpatialReach reach) {
        this.reach = reach;
        this.segment = reach.outerRadius() / reach.joints();
        this.rest = reach.maxHeight();
    }

    /**
     * @param reach the volume of a spatial arm
     * @return the set of its points
     */
    public static SpatialReachableSet of(SpatialReach reach) {
        return new SpatialReachableSet(Objects.requireNonNull(reach, "reach"));
    }

    /** @return the volume this set stands for */
    public SpatialReach region() {
        return reach;
    }

    /** @return 3 */
    @Override
    public int dimension() {
        return 3;
    }

    /** @return 2L, as {@link SpatialReach#diameter()} */
    @Override
    public double diameter() {
        return reach.diameter();
    }

    @Override
    public boolean contains(double[] point) {
        Vectors.check(point, 3, "point");
        return reach.contains(point);
    }

    @Override
    public double[] nearest(double[] point) {
        if (contains(point)) {
            return point.clone();
        }
        double rho = Math.hypot(point[0], point[1]);
        double ux = rho > 0 ? point[0] / rho : 1;
        double uy = rho > 0 ? point[1] / rho : 0;
        double z = point[2];
        double outer = Math.hypot(rho - segment, z);
        double r;
        double h;
        if (outer > rest) {
            r = segment + rest * (rho - segment) / outer;
            h = rest * z / outer;
        } else {
            double inner = Math.hypot(rho + segment, z);
            r = -segment + rest * (rho + segment) / inner;
            h = rest * z / inner;
            if (r < 0) {
                r = 0;
                h = Math.copySign(Math.sqrt(rest * rest - segment * segment), z);
            }
        }
        return new double[] {r * ux, r * uy, h};
    }

    @Override
    public String toString() {
        return "SpatialReachableSet[" + reach + "]";
    }
}
