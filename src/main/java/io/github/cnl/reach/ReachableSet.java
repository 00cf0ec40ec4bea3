package io.github.cnl.reach;

import io.github.cnl.tasks.arm.ArmKinematics;
import io.github.cnl.tasks.arm.PlanarArm;
import io.github.cnl.tasks.arm.SpatialArm;
import io.github.cnl.tasks.arm.SpatialReach;
import java.util.Objects;

/**
 * The points of the task space an arm reaches, as the closed loop needs them: whether a goal can be
 * reached, the nearest point that can (what a goal outside is replaced by), and the diameter that
 * normalises goal errors. Implemented by {@link ReachableShell} (the annulus of a planar arm, a ball
 * or a spherical shell) and {@link SpatialReachableSet} (the volume of a {@link SpatialArm}).
 * Immutable.
 */
public interface ReachableSet {

    /** {@return the number of coordinates d} */
    int dimension();

    /** {@return the diameter of the set, the normaliser of the goal error} */
    double diameter();

    /**
     * {@return whether the point lies in the set, borders included (to a relative 1e-12)}
     *
     * @param point d finite coordinates (not modified)
     * @throws IllegalArgumentException if the point is malformed
     */
    boolean contains(double[] point);

    /**
     * {@return a new array: the point itself when it lies in the set, else the point of the set nearest to
     * it}
     *
     * @param point d finite coordinates (not modified)
     * @throws IllegalArgumentException if the point is malformed
     */
    double[] nearest(double[] point);

    /**
     * The reachable set of an arm: {@link ReachableShell#of(PlanarArm)} for a planar arm,
     * {@link SpatialReachableSet#of(SpatialReach)} for a spatial one, and for any other arm (a robot's
     * chain) the ball of its {@link ArmKinematics#totalLength()} around the base, the bound its
     * description gives (its goals are where its postures put the tip, reachable by construction).
     *
     * @param arm an arm (a spatial arm of 3 to 30 joints)
     * @return its reachable set
     * @throws IllegalArgumentException if the arm is a spatial arm whose volume is not characterised
     */
    static ReachableSet of(ArmKinematics arm) {
        Objects.requireNonNull(arm, "arm");
        if (arm instanceof PlanarArm planar) {
            return ReachableShell.of(planar);
        }
        if (arm instanceof SpatialArm spatial) {
            return SpatialReachableSet.of(SpatialReach.of(spatial));
        }
        return new ReachableShell(arm.taskDimension(), 0, arm.totalLength());
    }
}
