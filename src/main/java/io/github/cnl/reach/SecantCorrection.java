package io.github.cnl.reach;

import io.github.cnl.core.model.Cholesky;
import java.util.List;

/**
 * The least-change multi-secant correction of a Jacobian: given a prior J and observations
 * (θ<sub>i</sub>, x<sub>i</sub>) around a base (θ<sub>b</sub>, x<sub>b</sub>), the correction C
 * of smallest Frobenius norm with (J + C) Δθ<sub>i</sub> = Δx<sub>i</sub> for every observation
 * (Δ relative to the base): C = (ΔX − J ΔΘ) ΔΘ⁺. The corrected linear model is exact through each
 * observation while they are at most n and independent, and their least-squares fit beyond.
 *
 * <p>With a prior of support s (the joint-space radius of the data it was made of), an observation
 * is a chord, not a tangent: it misses the base's Jacobian by the curvature over its length
 * ℓ<sub>i</sub> = |Δθ<sub>i</sub>|. The correction then minimises
 * |C|² + Σ<sub>i</sub> |(J + C) Δθ<sub>i</sub> − Δx<sub>i</sub>|² s² / (κ² ℓ<sub>i</sub>⁴)
 * (κ = {@value #CURVATURE}: the chord's error grows as ℓ², the prior's as s), that is
 * C = R (ΔΘᵀΔΘ + D)⁻¹ ΔΘᵀ with D = diag(κ² ℓ<sub>i</sub>⁴ / s²): still exact in the limit of short
 * steps, but steps that are nearly dependent (the damped steps of a d-dimensional task all lie near
 * the d-dimensional row space of the Jacobian) can no longer blow the correction up by fitting
 * their curvature through their tiny independent parts. A relative 1e-12 of the Gram matrix's
 * trace is added to its diagonal too, so that nearly repeated steps stay solvable.
 */
final class SecantCorrection {

    private static final double RELATIVE_REGULARISATION = 1e-12;
    /** κ, per radian: how far a chord's slope is taken to be off the tangent's, relative to the prior's error. */
    static final double CURVATURE = 0.01;

    private SecantCorrection() {
    }

    /**
     * The correction of a prior of unbounded support: exact through every observation (D = 0).
     *
     * @param prior J, d × n (not modified)
     * @param postures the observed postures (the base's own may be among them: it is skipped)
     * @param positions their observed positions, in the same order
     * @param base the index of the base among them
     * @return a new matrix J + C
     */
    static double[][] corrected(double[][] prior, List<double[]> postures, List<double[]> positions, int base) {
        return corrected(prior, postures, positions, base, Double.POSITIVE_INFINITY);
    }

    /**
     * @param prior J, d × n (not modified)
     * @param postures the observed postures (the base's own may be among them: it is skipped)
     * @param positions their observed positions, in the same order
     * @param base the index of the base among them
     * @param support s &gt; 0, the prior's support in radians (+∞: exact through every observation)
     * @return a new matrix J + C
     */
    static double[][] corrected(double[][] prior, List<double[]> postures, List<double[]> positions, int base,
            double support) {
        int d = prior.length;
        int n = prior[0].length;
        double[] basePosture = postures.get(base);
        double[] basePosition = positions.get(base);
        int m = postures.size() - 1;
        if (!(support > 0)) {
            throw new IllegalArgumentException("support must be > 0, got " + support);
        }
        double[][] result = new double[d][];
        for (int a = 0; a < d; a++) {
            result[a] = prior[a].clone();
        }
        if (m < 1) {
            return result;
        }
        double[][] dt = new double[m][n];
        double[][] residual = new double[m][d];
        int row = 0;
        for (int i = 0; i < postures.size(); i++) {
            if (i == base) {
                continue;
            }
            JointSpace.difference(postures.get(i), basePosture, dt[row]);
            double[] x = positions.get(i);
            for (int a = 0; a < d; a++) {
                double s = x[a] - basePosition[a];
                for (int j = 0; j < n; j++) {
                    s -= prior[a][j] * dt[row][j];
                }
                residual[row][a] = s;
            }
            row++;
        }
        if (m <= n || support < Double.POSITIVE_INFINITY) {
            correctFromObservationSide(dt, residual, result, support);
        } else {
            correctFromJointSide(dt, residual, result);
        }
        return result;
    }

    /**
     * The part of a step that leaves the span of the observed displacements ΔΘ (relative to the
     * base), where the corrected Jacobian is still the prior's guess.
     *
     * @param step Δθ (not modified)
     * @param postures the observed postures
     * @param base the index of the base among them
     * @return a new vector, the component of Δθ orthogonal to every θ<sub>i</sub> − θ<sub>b</sub>
     */
    static double[] unobserved(double[] step, List<double[]> postures, int base) {
        int n = step.length;
        double[] basePosture = postures.get(base);
        List<double[]> basis = new java.util.ArrayList<>();
        double[] v = new double[n];
        for (int i = 0; i < postures.size() && basis.size() < n; i++) {
            if (i == base) {
                continue;
            }
            JointSpace.difference(postures.get(i), basePosture, v);
            double before = Vectors.norm(v);
            for (double[] q : basis) {
                double dot = 0;
                for (int j = 0; j < n; j++) {
                    dot += q[j] * v[j];
                }
                for (int j = 0; j < n; j++) {
                    v[j] -= dot * q[j];
                }
            }
            double after = Vectors.norm(v);
            if (after > 1e-9 * before && after > 0) {
                double[] q = new double[n];
                for (int j = 0; j < n; j++) {
                    q[j] = v[j] / after;
                }
                basis.add(q);
            }
        }
        double[] u = step.clone();
        for (double[] q : basis) {
            double dot = 0;
            for (int j = 0; j < n; j++) {
                dot += q[j] * u[j];
            }
            for (int j = 0; j < n; j++) {
                u[j] -= dot * q[j];
            }
        }
        return u;
    }

    /** C = R (ΔΘᵀΔΘ + D)⁻¹ ΔΘᵀ through the m × m Gram matrix. */
    private static void correctFromObservationSide(double[][] dt, double[][] residual, double[][] result,
            double support) {
        int m = dt.length;
        int n = dt[0].length;
        int d = result.length;
        double[][] gram = new double[m][m];
        double trace = 0;
        for (int i = 0; i < m; i++) {
            for (int k = 0; k <= i; k++) {
                double s = 0;
                for (int j = 0; j < n; j++) {
                    s += dt[i][j] * dt[k][j];
                }
                gram[i][k] = s;
            }
            trace += gram[i][i];
        }
        if (!(trace > 0)) {
            return;
        }
        double chord = support < Double.POSITIVE_INFINITY ? CURVATURE * CURVATURE / (support * support) : 0;
        for (int i = 0; i < m; i++) {
            double squaredLength = gram[i][i];
            gram[i][i] += RELATIVE_REGULARISATION * trace + chord * squaredLength * squaredLength;
        }
        double[][] y = new double[d][m];
        for (int a = 0; a < d; a++) {
            for (int i = 0; i < m; i++) {
                y[a][i] = residual[i][a];
            }
        }
        if (!Cholesky.solve(gram, m, y, d)) {
            return;
        }
        for (int a = 0; a < d; a++) {
            for (int i = 0; i < m; i++) {
                double c = y[a][i];
                for (int j = 0; j < n; j++) {
                    result[a][j] += c * dt[i][j];
                }
            }
        }
    }

    /** C = R ΔΘᵀ (ΔΘ ΔΘᵀ)⁻¹ through the n × n matrix, when there are more observations than joints. */
    private static void correctFromJointSide(double[][] dt, double[][] residual, double[][] result) {
        int m = dt.length;
        int n = dt[0].length;
        int d = result.length;
        double[][] h = new double[n][n];
        double[][] z = new double[d][n];
        double trace = 0;
        for (int i = 0; i < m; i++) {
            for (int p = 0; p < n; p++) {
                for (int q = 0; q <= p; q++) {
                    h[p][q] += dt[i][p] * dt[i][q];
                }
                for (int a = 0; a < d; a++) {
                    z[a][p] += residual[i][a] * dt[i][p];
                }
            }
        }
        for (int p = 0; p < n; p++) {
            trace += h[p][p];
        }
        if (!(trace > 0)) {
            return;
        }
        for (int p = 0; p < n; p++) {
            h[p][p] += RELATIVE_REGULARISATION * trace;
        }
        if (!Cholesky.solve(h, n, z, d)) {
            return;
        }
        for (int a = 0; a < d; a++) {
            for (int j = 0; j < n; j++) {
                result[a][j] += z[a][j];
            }
        }
    }
}
