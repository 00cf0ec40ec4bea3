package io.github.cnl.tasks.arm;

import io.github.cnl.core.SeededRandom;

/**
 * Damped least squares (Levenberg-Marquardt) on an arm's exact forward model, from random starts:
 * the test's way of asking whether a point is reachable.
 */
final class ExactReaching {

    private static final int ITERATIONS = 400;

    private ExactReaching() {
    }

    /**
     * @param arm the arm
     * @param goal the point to reach
     * @param starts the most random starts to try
     * @param tolerance the distance at which a start succeeds
     * @param rng draws the starting postures
     * @return the smallest distance to the goal reached over the starts tried
     */
    static double closest(ArmKinematics arm, double[] goal, int starts, double tolerance, SeededRandom rng) {
        double best = Double.POSITIVE_INFINITY;
        for (int s = 0; s < starts && best > tolerance; s++) {
            double[] theta = new double[arm.joints()];
            for (int k = 0; k < theta.length; k++) {
                theta[k] = Angles.TWO_PI * rng.nextDouble() - Math.PI;
            }
            best = Math.min(best, descend(arm, goal, theta, tolerance));
        }
        return best;
    }

    private static double descend(ArmKinematics arm, double[] goal, double[] theta, double tolerance) {
        int d = goal.length;
        int n = theta.length;
        double lambda = 1e-2;
        double[] e = residual(arm, goal, theta);
        double err = norm(e);
        for (int it = 0; it < ITERATIONS && err > tolerance && lambda < 1e10; it++) {
            double[][] j = arm.jacobian(theta);
            // (J Jᵀ + λ I) y = e, then Δθ = Jᵀ y.
            double[][] a = new double[d][d + 1];
            for (int r = 0; r < d; r++) {
                for (int c = 0; c < d; c++) {
                    double s = 0;
                    for (int k = 0; k < n; k++) {
                        s += j[r][k] * j[c][k];
                    }
                    a[r][c] = s + (r == c ? lambda : 0);
                }
                a[r][d] = e[r];
            }
            double[] y = solve(a);
            double[] next = theta.clone();
            for (int k = 0; k < n; k++) {
                double s = 0;
                for (int r = 0; r < d; r++) {
                    s += j[r][k] * y[r];
                }
                next[k] += s;
            }
            double[] ne = residual(arm, goal, next);
            double nerr = norm(ne);
            if (nerr < err) {
                theta = next;
                e = ne;
                err = nerr;
                lambda = Math.max(lambda / 3, 1e-12);
            } else {
                lambda *= 4;
            }
        }
        return err;
    }

    private static double[] residual(ArmKinematics arm, double[] goal, double[] theta) {
        double[] p = arm.position(theta);
        double[] e = new double[goal.length];
        for (int i = 0; i < e.length; i++) {
            e[i] = goal[i] - p[i];
        }
        return e;
    }

    private static double norm(double[] v) {
        double s = 0;
        for (double x : v) {
            s += x * x;
        }
        return Math.sqrt(s);
    }

    /** Gaussian elimination with partial pivoting on an augmented d × (d + 1) matrix (modified). */
    private static double[] solve(double[][] a) {
        int d = a.length;
        for (int c = 0; c < d; c++) {
            int p = c;
            for (int r = c + 1; r < d; r++) {
                if (Math.abs(a[r][c]) > Math.abs(a[p][c])) {
                    p = r;
                }
            }
            double[] t = a[c];
            a[c] = a[p];
            a[p] = t;
            for (int r = c + 1; r < d; r++) {
                double f = a[r][c] / a[c][c];
                for (int k = c; k <= d; k++) {
                    a[r][k] -= f * a[c][k];
                }
            }
        }
        double[] x = new double[d];
        for (int r = d - 1; r >= 0; r--) {
            double s = a[r][d];
            for (int k = r + 1; k < d; k++) {
                s -= a[r][k] * x[k];
            }
            x[r] = s / a[r][r];
        }
        return x;
    }
}
