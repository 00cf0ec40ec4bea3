package io.github.cnl.reach;

import io.github.cnl.tasks.arm.Angles;

/**
 * Differences and distances between postures. Every joint angle is a point of the circle (the
 * position of an arm is 2π-periodic in each of them, and θ<sub>1</sub> is drawn on the whole
 * circle), so a difference is wrapped into [−π, π) joint by joint: postures on both sides of ±π are
 * neighbours. Angles in radians.
 */
final class JointSpace {

    private JointSpace() {
    }

    /**
     * @param a a posture (not modified)
     * @param b a posture of the same length (not modified)
     * @param out receives a − b, each coordinate wrapped into [−π, π) (modified)
     */
    static void difference(double[] a, double[] b, double[] out) {
        for (int j = 0; j < out.length; j++) {
            out[j] = Angles.wrap(a[j] - b[j]);
        }
    }

    /**
     * @param posture a posture (not modified)
     * @return a new array, every angle wrapped into [−π, π)
     */
    static double[] wrapped(double[] posture) {
        double[] w = new double[posture.length];
        for (int j = 0; j < w.length; j++) {
            w[j] = Angles.wrap(posture[j]);
        }
        return w;
    }

    /**
     * The difference of two angles already in [−π, π), wrapped into [−π, π) by one turn at most.
     *
     * @param a an angle in [−π, π)
     * @param b an angle in [−π, π)
     * @return a − b, plus or minus 2π if needed
     */
    static double wrappedDifference(double a, double b) {
        double d = a - b;
        if (d >= Math.PI) {
            return d - Angles.TWO_PI;
        }
        if (d < -Math.PI) {
            return d + Angles.TWO_PI;
        }
        return d;
    }

    /**
     * @param flat postures stored one after the other, every angle in [−π, π) (not modified)
     * @param row the index of the posture in {@code flat}
     * @param b a posture of {@code b.length} joints, every angle in [−π, π) (not modified)
     * @param limit a squared distance beyond which the sum may stop early
     * @return the squared distance between posture {@code row} and {@code b}, wrapped differences;
     *     some value above {@code limit} once the partial sum exceeds it
     */
    static double distanceSquared(double[] flat, int row, double[] b, double limit) {
        int n = b.length;
        int base = row * n;
        double s = 0;
        for (int j = 0; j < n; j++) {
            double d = wrappedDifference(flat[base + j], b[j]);
            s += d * d;
            if (s > limit) {
                return s;
            }
        }
        return s;
    }
}
