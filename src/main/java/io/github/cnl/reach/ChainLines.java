package io.github.cnl.reach;

import java.util.Arrays;

/**
 * The structure of a serial chain as {@link ChainJacobian} fits it: joint j's axis line
 * (ω<sub>j</sub>, p<sub>j</sub>) at a reference posture θ<sub>a</sub> and the tip x<sub>a</sub>
 * there, so that the tip at any posture is x(θ<sub>a</sub> + δ) =
 * T<sub>1</sub>(δ<sub>1</sub>) ··· T<sub>n</sub>(δ<sub>n</sub>) x<sub>a</sub>, T<sub>j</sub>(δ) the
 * rotation by δ about line j, or for a sliding joint the translation by δ along ω<sub>j</sub>
 * (the product of exponentials with θ<sub>a</sub> as reference). The parameters are flat, 6n + 3
 * of them: for each joint its axis ω<sub>j</sub> (any length, read as its direction) and a point
 * p<sub>j</sub> of its line (unused for a sliding joint), then x<sub>a</sub>. Not thread-safe (its
 * scratch is its own).
 */
final class ChainLines {

    private final int n;
    private final boolean[] sliding;
    private final double[] params;
    private final double[] reference;
    private final double[] delta;
    private final double[][] points;
    private final double[][] rotations;
    private final double[] prefix = new double[9];
    private final double[] next = new double[9];

    /**
     * @param n the number of joints
     * @param params the 6n + 3 parameters (copied)
     * @param reference the reference posture θ<sub>a</sub>, n angles wrapped into [−π, π) (copied)
     * @param sliding which joints slide instead of turning, n flags (copied)
     */
    ChainLines(int n, double[] params, double[] reference, boolean[] sliding) {
        if (params.length != 6 * n + 3 || reference.length != n) {
            throw new IllegalArgumentException("a chain of " + n + " joints has " + (6 * n + 3)
                    + " parameters and a reference of " + n + " angles, got " + params.length + " and "
                    + reference.length);
        }
        this.n = n;
        this.sliding = sliding.clone();
        this.params = params.clone();
        this.reference = reference.clone();
        this.delta = new double[n];
        this.points = new double[n + 1][3];
        this.rotations = new double[n][9];
    }

    /**
     * Writes the tip the parameters predict at offset δ from the reference: x<sub>a</sub> carried
     * by T<sub>n</sub> first, T<sub>1</sub> last.
     *
     * @param p the 6n + 3 parameters
     * @param n the number of joints
     * @param sliding which joints slide, n flags
     * @param delta the n joint offsets (radians, or the task's length unit for a sliding joint)
     * @param out receives the 3 coordinates
     */
    static void position(double[] p, int n, boolean[] sliding, double[] delta, double[] out) {
        double y0 = p[6 * n];
        double y1 = p[6 * n + 1];
        double y2 = p[6 * n + 2];
        for (int j = n - 1; j >= 0; j--) {
            double wx = p[6 * j];
            double wy = p[6 * j + 1];
            double wz = p[6 * j + 2];
            double length = Math.sqrt(wx * wx + wy * wy + wz * wz);
            wx /= length;
            wy /= length;
            wz /= length;
            if (sliding[j]) {
                y0 += delta[j] * wx;
                y1 += delta[j] * wy;
                y2 += delta[j] * wz;
                continue;
            }
            double vx = y0 - p[6 * j + 3];
            double vy = y1 - p[6 * j + 4];
            double vz = y2 - p[6 * j + 5];
            double c = Math.cos(delta[j]);
            double s = Math.sin(delta[j]);
            double dot = wx * vx + wy * vy + wz * vz;
            y0 = p[6 * j + 3] + vx * c + (wy * vz - wz * vy) * s + wx * dot * (1 - c);
            y1 = p[6 * j + 4] + vy * c + (wz * vx - wx * vz) * s + wy * dot * (1 - c);
            y2 = p[6 * j + 5] + vz * c + (wx * vy - wy * vx) * s + wz * dot * (1 - c);
        }
        out[0] = y0;
        out[1] = y1;
        out[2] = y2;
    }

    /**
     * {@return the tip the structure predicts at a posture}
     *
     * @param posture n angles in radians (and lengths for sliding joints)
     */
    double[] position(double[] posture) {
        for (int j = 0; j < n; j++) {
            delta[j] = JointSpace.wrappedDifference(posture[j], reference[j]);
        }
        double[] y = new double[3];
        position(params, n, sliding, delta, y);
        return y;
    }

    /**
     * {@return the relative miss of the structure over the first {@code count} stored situations:
     *     the RMS distance from each observed position to the predicted one, over the RMS distance
     *     of the observed positions from their mean; infinite if they do not spread}
     *
     * @param samples the store
     * @param count how many of its first situations, &ge; 1 and &le; its size
     */
    double relativeMiss(SampleStore samples, int count) {
        double[] wrapped = samples.wrappedPosturesView();
        double[] positions = samples.positionsView();
        double[] mean = new double[3];
        for (int i = 0; i < count; i++) {
            for (int c = 0; c < 3; c++) {
                mean[c] += positions[3 * i + c] / count;
            }
        }
        double miss = 0;
        double spread = 0;
        double[] y = new double[3];
        for (int i = 0; i < count; i++) {
            for (int j = 0; j < n; j++) {
                delta[j] = JointSpace.wrappedDifference(wrapped[i * n + j], reference[j]);
            }
            position(params, n, sliding, delta, y);
            for (int c = 0; c < 3; c++) {
                double e = y[c] - positions[3 * i + c];
                double s = positions[3 * i + c] - mean[c];
                miss += e * e;
                spread += s * s;
            }
        }
        return spread > 0 ? Math.sqrt(miss / spread) : Double.POSITIVE_INFINITY;
    }

    /**
     * {@return the Jacobian of the structure's tip at a posture, 3 × n: column j is
     *     Q<sub>j</sub> (ω<sub>j</sub> × (z<sub>j</sub> − p<sub>j</sub>)), z<sub>j</sub> the point
     *     T<sub>j</sub> ··· T<sub>n</sub> x<sub>a</sub> and Q<sub>j</sub> the rotation of
     *     T<sub>1</sub> ··· T<sub>j−1</sub>; Q<sub>j</sub> ω<sub>j</sub> for a sliding joint}
     *
     * @param posture n angles in radians
     */
    double[][] jacobian(double[] posture) {
        for (int j = 0; j < n; j++) {
            delta[j] = JointSpace.wrappedDifference(posture[j], reference[j]);
        }
        carry(params, n, sliding, delta, rotations, points);
        double[][] jacobian = new double[3][n];
        Arrays.fill(prefix, 0);
        prefix[0] = 1;
        prefix[4] = 1;
        prefix[8] = 1;
        for (int j = 0; j < n; j++) {
            double[] w = unitAxis(params, j);
            double rx = points[j][0] - params[6 * j + 3];
            double ry = points[j][1] - params[6 * j + 4];
            double rz = points[j][2] - params[6 * j + 5];
            double cx = sliding[j] ? w[0] : w[1] * rz - w[2] * ry;
            double cy = sliding[j] ? w[1] : w[2] * rx - w[0] * rz;
            double cz = sliding[j] ? w[2] : w[0] * ry - w[1] * rx;
            for (int a = 0; a < 3; a++) {
                jacobian[a][j] = prefix[3 * a] * cx + prefix[3 * a + 1] * cy + prefix[3 * a + 2] * cz;
            }
            double[] r = rotations[j];
            for (int a = 0; a < 3; a++) {
                for (int b = 0; b < 3; b++) {
                    next[3 * a + b] = prefix[3 * a] * r[b] + prefix[3 * a + 1] * r[3 + b] + prefix[3 * a + 2] * r[6 + b];
                }
            }
            System.arraycopy(next, 0, prefix, 0, 9);
        }
        return jacobian;
    }

    /**
     * Carries the tip through the joints, T<sub>n</sub> first: {@code points[j]} becomes
     * T<sub>j</sub> ··· T<sub>n</sub> x<sub>a</sub> ({@code points[n]} = x<sub>a</sub>) and
     * {@code rotations[j]} the rotation R<sub>j</sub> of T<sub>j</sub> (the identity for a sliding joint).
     *
     * @param p the 6n + 3 parameters
     * @param n the number of joints
     * @param sliding which joints slide, n flags
     * @param delta the n joint offsets
     * @param rotations receives the n rotations, 9 entries each, row-major
     * @param points receives the n + 1 points, 3 coordinates each
     */
    static void carry(double[] p, int n, boolean[] sliding, double[] delta, double[][] rotations, double[][] points) {
        points[n][0] = p[6 * n];
        points[n][1] = p[6 * n + 1];
        points[n][2] = p[6 * n + 2];
        for (int j = n - 1; j >= 0; j--) {
            double[] w = unitAxis(p, j);
            double[] r = rotations[j];
            if (sliding[j]) {
                Arrays.fill(r, 0);
                r[0] = 1;
                r[4] = 1;
                r[8] = 1;
                for (int c = 0; c < 3; c++) {
                    points[j][c] = points[j + 1][c] + delta[j] * w[c];
                }
                continue;
            }
            rotation(w, delta[j], r);
            double vx = points[j + 1][0] - p[6 * j + 3];
            double vy = points[j + 1][1] - p[6 * j + 4];
            double vz = points[j + 1][2] - p[6 * j + 5];
            points[j][0] = p[6 * j + 3] + r[0] * vx + r[1] * vy + r[2] * vz;
            points[j][1] = p[6 * j + 4] + r[3] * vx + r[4] * vy + r[5] * vz;
            points[j][2] = p[6 * j + 5] + r[6] * vx + r[7] * vy + r[8] * vz;
        }
    }

    /**
     * Writes the rotation matrix by an angle about a unit axis, row-major (Rodrigues' formula).
     *
     * @param w the unit axis
     * @param angle radians
     * @param r receives the 9 entries
     */
    static void rotation(double[] w, double angle, double[] r) {
        double c = Math.cos(angle);
        double s = Math.sin(angle);
        double t = 1 - c;
        r[0] = c + w[0] * w[0] * t;
        r[1] = w[0] * w[1] * t - w[2] * s;
        r[2] = w[0] * w[2] * t + w[1] * s;
        r[3] = w[1] * w[0] * t + w[2] * s;
        r[4] = c + w[1] * w[1] * t;
        r[5] = w[1] * w[2] * t - w[0] * s;
        r[6] = w[2] * w[0] * t - w[1] * s;
        r[7] = w[2] * w[1] * t + w[0] * s;
        r[8] = c + w[2] * w[2] * t;
    }

    /**
     * {@return joint j's axis ω<sub>j</sub> of the parameters, as a unit vector}
     *
     * @param p the 6n + 3 parameters
     * @param j a joint
     */
    static double[] unitAxis(double[] p, int j) {
        double x = p[6 * j];
        double y = p[6 * j + 1];
        double z = p[6 * j + 2];
        double length = Math.sqrt(x * x + y * y + z * z);
        return new double[] {x / length, y / length, z / length};
    }
}
