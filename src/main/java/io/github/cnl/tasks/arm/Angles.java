package io.github.cnl.tasks.arm;

/**
 * Angle arithmetic in radians.
 *
 * <p><b>Not part of the stable API</b>: public only for the reaching package
 * ({@code io.github.cnl.reach}); it may change in any release (README, "Stable API").
 */
public final class Angles {

    /** 2π as a double. */
    public static final double TWO_PI = 2 * Math.PI;

    private Angles() {
    }

    /**
     * Wraps an angle into [−π, π): an angle already in that interval is returned unchanged, and
     * {@code wrap(π)} is −π. The result differs from {@code radians} by a multiple of 2π (of the
     * double {@link #TWO_PI}, the remainder being computed exactly).
     *
     * @param radians an angle, in radians
     * @return the equivalent angle in [−π, π); NaN if {@code radians} is NaN or infinite
     */
    public static double wrap(double radians) {
        if (radians >= -Math.PI && radians < Math.PI) {
            return radians;
        }
        double r = radians % TWO_PI;
        // r lies in (-2π, 2π) and, by Sterbenz's lemma, both corrections below are exact.
        if (r >= Math.PI) {
            r -= TWO_PI;
        } else if (r < -Math.PI) {
            r += TWO_PI;
        }
        return r;
    }
}
