package io.github.cnl.reach;

import io.github.cnl.core.model.Cholesky;

/**
 * The damped least-squares step of a linear model "x + J Δθ": Δθ = Jᵀ (J Jᵀ + μ² I)⁻¹ e, the
 * minimiser of |e − J Δθ|² + μ² |Δθ|², with μ² = min(λ², λ |e|) (Levenberg-Marquardt damping that
 * fades as the error does, so that the last steps to a goal near a singular posture, such as the
 * rim of the reachable zone, are not slowed down by the damping), and its shortening under the
 * Jacobian's uncertainty. Scratch arrays are
 * reused: one instance per thread.
 */
final class DampedStep {

    private final int n;
    private final int d;
    private final double[][] gram;
    private final double[][] y;

    /**
     * @param joints n
     * @param taskDimension d
     */
    DampedStep(int joints, int taskDimension) {
        this.n = joints;
        this.d = taskDimension;
        this.gram = new double[taskDimension][taskDimension];
        this.y = new double[1][taskDimension];
    }

    /**
     * Computes the damped step.
     *
     * @param jacobian the d × n matrix (not modified)
     * @param error e, the d coordinates of goal − x (not modified)
     * @param damping λ &ge; 0, length units
     * @param out receives Δθ (modified); all 0 if J Jᵀ + λ² I is singular to working precision
     */
    void step(double[][] jacobian, double[] error, double damping, double[] out) {
        double lambda2 = damping * damping;
        lambda2 = Math.min(lambda2, damping * Vectors.norm(error));
        for (int a = 0; a < d; a++) {
            double[] ja = jacobian[a];
            for (int b = 0; b <= a; b++) {
                double[] jb = jacobian[b];
                double s = 0;
                for (int j = 0; j < n; j++) {
                    s += ja[j] * jb[j];
                }
                gram[a][b] = s;
            }
            gram[a][a] += lambda2;
            y[0][a] = error[a];
        }
        if (!Cholesky.solve(gram, d, y, 1)) {
            java.util.Arrays.fill(out, 0);
            return;
        }
        for (int j = 0; j < n; j++) {
            double s = 0;
            for (int a = 0; a < d; a++) {
                s += jacobian[a][j] * y[0][a];
            }
            out[j] = s;
        }
    }

    /**
     * The damped step from a posture within joint limits, by an active set: a joint the step would
     * take out of its range is fixed at the bound it crosses, its move subtracted from the error, and
     * the step solved again over the other joints (their columns alone), until no joint leaves its
     * range; at most n rounds. Without any joint leaving, the step is {@link #step}'s.
     *
     * @param jacobian the d × n matrix (not modified)
     * @param error e, goal − x (not modified)
     * @param damping λ &ge; 0
     * @param base the posture the step starts from (not modified); a value outside its range is
     *     first brought to it
     * @param limits the joints' ranges
     * @param out receives Δθ, with base + Δθ within the limits up to the rounding of that sum (the
     *     callers clamp it) (modified)
     */
    void stepWithin(double[][] jacobian, double[] error, double damping, double[] base,
            io.github.cnl.tasks.arm.JointLimits limits, double[] out) {
        double[][] free = new double[d][];
        for (int a = 0; a < d; a++) {
            free[a] = jacobian[a].clone();
        }
        boolean[] fixed = new boolean[n];
        double[] fixedMove = new double[n];
        double[] rest = error.clone();
        for (int j = 0; j < n; j++) {
            double inside = Math.min(limits.upper(j), Math.max(limits.lower(j), base[j]));
            if (inside != base[j]) {
                fixJoint(j, inside - base[j], jacobian, free, fixed, fixedMove, rest);
            }
        }
        for (int round = 0; round < n; round++) {
            step(free, rest, damping, out);
            boolean left = false;
            for (int j = 0; j < n; j++) {
                if (fixed[j]) {
                    continue;
                }
                double to = base[j] + out[j];
                if (to > limits.upper(j) || to < limits.lower(j)) {
                    double bound = to > limits.upper(j) ? limits.upper(j) : limits.lower(j);
                    fixJoint(j, bound - base[j], jacobian, free, fixed, fixedMove, rest);
                    left = true;
                }
            }
            if (!left) {
                break;
            }
        }
        for (int j = 0; j < n; j++) {
            if (fixed[j]) {
                out[j] = fixedMove[j];
            } else {
                out[j] = Math.min(limits.upper(j) - base[j], Math.max(limits.lower(j) - base[j], out[j]));
            }
        }
    }

    private void fixJoint(int j, double move, double[][] jacobian, double[][] free, boolean[] fixed,
            double[] fixedMove, double[] rest) {
        fixed[j] = true;
        fixedMove[j] = move;
        for (int a = 0; a < d; a++) {
            free[a][j] = 0;
            rest[a] -= jacobian[a][j] * move;
        }
    }

    /**
     * Shortens a step by the factor α that minimises the expected landing error when the move the
     * Jacobian predicts, p = J Δθ, is off by a random vector of relative size ρ:
     * E(α)² = |e − α p|² + α² ρ² |p|², minimal at α = (e·p) / (|p|² (1 + ρ²)), clipped to [0, 1].
     * With ρ = 0 and no damping the step is kept whole and E = 0.
     *
     * @param jacobian J, d × n (not modified)
     * @param error e (not modified)
     * @param rho ρ &ge; 0 (+∞: the step is dropped)
     * @param step Δθ, multiplied by α (modified)
     * @return α and, in the second cell, the expected landing error E(α) (a new array)
     */
    static double[] shrink(double[][] jacobian, double[] error, double rho, double[] step) {
        return shrink(jacobian, error, rho, step, step);
    }

    /**
     * As {@link #shrink(double[][], double[], double, double[])}, when only a part u of the step
     * is uncertain (the rest moves along directions where the Jacobian is known):
     * E(α)² = |e − α J Δθ|² + α² ρ² |J u|².
     *
     * @param jacobian J, d × n (not modified)
     * @param error e (not modified)
     * @param rho ρ &ge; 0 (+∞: the step is dropped if u is not 0)
     * @param step Δθ, multiplied by α (modified)
     * @param uncertain u, the uncertain part of Δθ (not modified; read before {@code step} is
     *     scaled, so it may be {@code step} itself)
     * @return α and, in the second cell, the expected landing error E(α) (a new array)
     */
    static double[] shrink(double[][] jacobian, double[] error, double rho, double[] step, double[] uncertain) {
        double pp = 0;
        double ep = 0;
        double uu = 0;
        for (int a = 0; a < jacobian.length; a++) {
            double p = 0;
            double u = 0;
            for (int j = 0; j < step.length; j++) {
                p += jacobian[a][j] * step[j];
                u += jacobian[a][j] * uncertain[j];
            }
            pp += p * p;
            ep += error[a] * p;
            uu += u * u;
        }
        double ee = 0;
        for (double e : error) {
            ee += e * e;
        }
        double spread = uu == 0 ? pp : pp + rho * rho * uu;
        double alpha = pp > 0 && Double.isFinite(spread) ? Math.max(0, Math.min(1, ep / spread)) : 0;
        for (int j = 0; j < step.length; j++) {
            step[j] *= alpha;
        }
        double expected = alpha == 0 ? ee : ee - 2 * alpha * ep + alpha * alpha * spread;
        return new double[] {alpha, Math.sqrt(Math.max(0, expected))};
    }

    /**
     * @param jacobian the d × n matrix
     * @param step Δθ
     * @param base x
     * @return a new array x + J Δθ
     */
    static double[] predict(double[][] jacobian, double[] step, double[] base) {
        double[] x = base.clone();
        for (int a = 0; a < x.length; a++) {
            double s = 0;
            for (int j = 0; j < step.length; j++) {
                s += jacobian[a][j] * step[j];
            }
            x[a] += s;
        }
        return x;
    }
}
