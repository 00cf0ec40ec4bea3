package io.github.cnl.reach;

import io.github.cnl.core.model.Cholesky;
import java.util.List;

/**
 * The least-change multi-secant correction of a Jacobian: given a prior J and observations
 * (θ<sub>i</sub>, x<sub>i</sub>) around a base (θ<sub>b</sub>, x<sub>b</sub>), the correction C
 * of smallest Frobenius norm with (J + C) Δθ<sub>i</sub> = Δx<sub>i</sub> for every observation
 * (Δ relative to the base): C = (ΔX − J ΔΘ) ΔΘ⁺. The corrected linear model is exact through each
 * observation while they are at most n and independent, and their least-squares fit beyond.
 * A relative 1e-12 of the Gram matrix's trace is added to its diagonal, so that nearly repeated
 * steps do not blow it up.
 */
final class SecantCorrection {

    private static final double RELATIVE_REGULARISATION = 1e-12;

    private SecantCorrection() {
    }

    /**
     * @param prior J, d × n (not modified)
     * @param postures the observed postures (the base's own may be among them: it is skipped)
     * @param positions their observed positions, in the same order
     * @param base the index of the base among them
     * @return a new matrix J + C
     */
    static double[][] corrected(double[][] prior, List<double[]> postures, List<double[]> positions, int base) {
        int d = prior.length;
        int n = prior[0].length;
        double[] basePosture = postures.get(base);
        double[] basePosition = positions.get(base);
        int m = postures.size() - 1;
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
        if (m <= n) {
            correctFromObservationSide(dt, residual, result);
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

    /** C = R (ΔΘᵀΔΘ)⁻¹ ΔΘᵀ through the m × m Gram matrix. */
    private static void correctFromObservationSide(double[][] dt, double[][] residual, double[][] result) {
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
        for (int i = 0; i < m; i++) {
            gram[i][i] += RELATIVE_REGULARISATION * trace;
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
