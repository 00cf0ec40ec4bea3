package io.github.cnl.bench.tables;

import io.github.cnl.core.SeededRandom;
import org.ejml.data.DMatrixRMaj;
import org.ejml.dense.row.factory.LinearSolverFactory_DDRM;
import org.ejml.interfaces.linsol.LinearSolverDense;

/**
 * The reference learners of the table benchmark, on inputs standardised by the training rows' mean
 * and standard deviation: nearest neighbour, the mean of the 10 nearest, local linear regression
 * (a weighted affine fit on the k nearest rows, Gaussian weights of bandwidth the k-th distance, k
 * chosen on a seeded fifth of the training rows held out, from 15 to 60) and kernel ridge
 * regression with an RBF kernel (batch, its width and ridge chosen likewise: an upper bound).
 */
public final class ReferenceLearners {

    /** The k tried by local linear regression. */
    static final int[] LLR_K = {15, 20, 30, 45, 60};
    /** The kernel widths tried, as factors of 1 / n (inputs standardised). */
    static final double[] KRR_GAMMA = {0.25, 0.5, 1, 2, 4};
    /** The ridges tried. */
    static final double[] KRR_RIDGE = {1e-6, 1e-4, 1e-2};

    private ReferenceLearners() {
    }

    /** Inputs standardised by the training inputs' mean and standard deviation. */
    private record Standard(double[] mean, double[] sd) {
        static Standard of(double[][] x) {
            int n = x[0].length;
            double[] mean = new double[n];
            double[] sd = new double[n];
            for (double[] row : x) {
                for (int i = 0; i < n; i++) {
                    mean[i] += row[i] / x.length;
                }
            }
            for (double[] row : x) {
                for (int i = 0; i < n; i++) {
                    sd[i] += (row[i] - mean[i]) * (row[i] - mean[i]) / x.length;
                }
            }
            for (int i = 0; i < n; i++) {
                sd[i] = sd[i] > 0 ? Math.sqrt(sd[i]) : 1;
            }
            return new Standard(mean, sd);
        }

        double[][] apply(double[][] x) {
            double[][] out = new double[x.length][mean.length];
            for (int r = 0; r < x.length; r++) {
                for (int i = 0; i < mean.length; i++) {
                    out[r][i] = (x[r][i] - mean[i]) / sd[i];
                }
            }
            return out;
        }
    }

    /**
     * @param table the table
     * @param k how many neighbours
     * @return the mean of the k nearest training rows' outputs, for every held-out row
     */
    public static double[][] nearest(BenchTable table, int k) {
        Standard s = Standard.of(table.trainInputs());
        return knnMean(s.apply(table.trainInputs()), table.trainOutputs(), s.apply(table.testInputs()), k);
    }

    private static double[][] knnMean(double[][] x, double[][] y, double[][] q, int k) {
        double[][] out = new double[q.length][y[0].length];
        for (int r = 0; r < q.length; r++) {
            int[] idx = nearestIndices(x, q[r], k, new double[k]);
            for (int j : idx) {
                for (int o = 0; o < y[0].length; o++) {
                    out[r][o] += y[j][o] / k;
                }
            }
        }
        return out;
    }

    /** The k nearest rows, nearest first; their distances in {@code dist}. */
    private static int[] nearestIndices(double[][] x, double[] q, int k, double[] dist) {
        int[] idx = new int[k];
        int size = 0;
        for (int j = 0; j < x.length; j++) {
            double d = 0;
            for (int i = 0; i < q.length; i++) {
                double g = x[j][i] - q[i];
                d += g * g;
            }
            if (size == k && d >= dist[k - 1]) {
                continue;
            }
            int at = size == k ? k - 1 : size++;
            while (at > 0 && dist[at - 1] > d) {
                dist[at] = dist[at - 1];
                idx[at] = idx[at - 1];
                at--;
            }
            dist[at] = d;
            idx[at] = j;
        }
        for (int i = 0; i < k; i++) {
            dist[i] = Math.sqrt(dist[i]);
        }
        return idx;
    }

    /**
     * @param table the table
     * @param seed the seed of the held-out fifth that chooses k
     * @return local linear regression's predictions for every held-out row, and the k chosen
     */
    public static Fit localLinear(BenchTable table, long seed) {
        Standard s = Standard.of(table.trainInputs());
        double[][] x = s.apply(table.trainInputs());
        double[][] y = table.trainOutputs();
        Split split = Split.of(x.length, seed);
        double best = Double.POSITIVE_INFINITY;
        int bestK = LLR_K[0];
        for (int k : LLR_K) {
            double[][] p = llr(split.pick(x, true), split.pick(y, true), split.pick(x, false), k);
            double e = relative(split.pick(y, false), p, split.pick(y, true));
            if (e < best) {
                best = e;
                bestK = k;
            }
        }
        return new Fit(llr(x, y, s.apply(table.testInputs()), bestK), "k " + bestK);
    }

    private static double[][] llr(double[][] x, double[][] y, double[][] q, int k) {
        int n = x[0].length;
        int m = y[0].length;
        double[][] out = new double[q.length][m];
        double[] dist = new double[k];
        for (int r = 0; r < q.length; r++) {
            int[] idx = nearestIndices(x, q[r], k, dist);
            double h = dist[k - 1] > 0 ? dist[k - 1] : 1;
            double[][] a = new double[n + 1][n + 1];
            double[][] b = new double[m][n + 1];
            double[] row = new double[n + 1];
            for (int t = 0; t < k; t++) {
                double w = Math.exp(-0.5 * (dist[t] / h) * (dist[t] / h));
                row[0] = 1;
                for (int i = 0; i < n; i++) {
                    row[i + 1] = x[idx[t]][i] - q[r][i];
                }
                for (int u = 0; u <= n; u++) {
                    for (int v = 0; v <= n; v++) {
                        a[u][v] += w * row[u] * row[v];
                    }
                    for (int o = 0; o < m; o++) {
                        b[o][u] += w * row[u] * y[idx[t]][o];
                    }
                }
            }
            for (int u = 1; u <= n; u++) {
                a[u][u] += 1e-6 * h * h;
            }
            DMatrixRMaj am = new DMatrixRMaj(a);
            LinearSolverDense<DMatrixRMaj> solver = LinearSolverFactory_DDRM.symmPosDef(n + 1);
            if (!solver.setA(am)) {
                continue;
            }
            for (int o = 0; o < m; o++) {
                DMatrixRMaj rhs = new DMatrixRMaj(n + 1, 1, true, b[o]);
                DMatrixRMaj sol = new DMatrixRMaj(n + 1, 1);
                solver.solve(rhs, sol);
                out[r][o] = sol.get(0);
            }
        }
        return out;
    }

    /**
     * @param table the table
     * @param seed the seed of the held-out fifth that chooses the width and the ridge
     * @return kernel ridge regression's predictions for every held-out row, and what was chosen
     */
    public static Fit kernelRidge(BenchTable table, long seed) {
        Standard s = Standard.of(table.trainInputs());
        double[][] x = s.apply(table.trainInputs());
        double[][] y = table.trainOutputs();
        int n = x[0].length;
        Split split = Split.of(x.length, seed);
        double best = Double.POSITIVE_INFINITY;
        double bestGamma = 1;
        double bestRidge = 1e-4;
        for (double g : KRR_GAMMA) {
            for (double ridge : KRR_RIDGE) {
                double[][] p = krr(split.pick(x, true), split.pick(y, true), split.pick(x, false), g / n, ridge);
                double e = relative(split.pick(y, false), p, split.pick(y, true));
                if (e < best) {
                    best = e;
                    bestGamma = g;
                    bestRidge = ridge;
                }
            }
        }
        return new Fit(krr(x, y, s.apply(table.testInputs()), bestGamma / n, bestRidge),
                "gamma " + bestGamma + "/n, ridge " + bestRidge);
    }

    private static double[][] krr(double[][] x, double[][] y, double[][] q, double gamma, double ridge) {
        int rows = x.length;
        int m = y[0].length;
        double[] ymean = new double[m];
        for (double[] r : y) {
            for (int o = 0; o < m; o++) {
                ymean[o] += r[o] / rows;
            }
        }
        DMatrixRMaj k = new DMatrixRMaj(rows, rows);
        for (int a = 0; a < rows; a++) {
            for (int b = 0; b <= a; b++) {
                double v = Math.exp(-gamma * distance2(x[a], x[b]));
                k.unsafe_set(a, b, v);
                k.unsafe_set(b, a, v);
            }
            k.unsafe_set(a, a, 1 + ridge);
        }
        DMatrixRMaj rhs = new DMatrixRMaj(rows, m);
        for (int a = 0; a < rows; a++) {
            for (int o = 0; o < m; o++) {
                rhs.unsafe_set(a, o, y[a][o] - ymean[o]);
            }
        }
        LinearSolverDense<DMatrixRMaj> solver = LinearSolverFactory_DDRM.chol(rows);
        if (!solver.setA(k)) {
            throw new IllegalStateException("kernel matrix not positive definite at ridge " + ridge);
        }
        DMatrixRMaj alpha = new DMatrixRMaj(rows, m);
        solver.solve(rhs, alpha);
        double[][] out = new double[q.length][m];
        for (int r = 0; r < q.length; r++) {
            for (int a = 0; a < rows; a++) {
                double v = Math.exp(-gamma * distance2(q[r], x[a]));
                for (int o = 0; o < m; o++) {
                    out[r][o] += v * alpha.unsafe_get(a, o);
                }
            }
            for (int o = 0; o < m; o++) {
                out[r][o] += ymean[o];
            }
        }
        return out;
    }

    private static double distance2(double[] a, double[] b) {
        double d = 0;
        for (int i = 0; i < a.length; i++) {
            double g = a[i] - b[i];
            d += g * g;
        }
        return d;
    }

    /** Worst output's RMSE ÷ the mean's, as {@link Score} computes it, on arrays. */
    static double relative(double[][] truth, double[][] predicted, double[][] train) {
        int m = truth[0].length;
        double worst = 0;
        for (int k = 0; k < m; k++) {
            double mean = 0;
            for (double[] r : train) {
                mean += r[k] / train.length;
            }
            double e = 0;
            double b = 0;
            for (int r = 0; r < truth.length; r++) {
                e += (predicted[r][k] - truth[r][k]) * (predicted[r][k] - truth[r][k]);
                b += (mean - truth[r][k]) * (mean - truth[r][k]);
            }
            worst = Math.max(worst, Math.sqrt(e / b));
        }
        return worst;
    }

    /**
     * Predictions and what was chosen to make them.
     *
     * @param predictions one row of m per held-out row
     * @param chosen the settings chosen on the training rows
     */
    public record Fit(double[][] predictions, String chosen) {
    }

    /** A seeded split of the training rows: four fifths to fit, one fifth to choose. */
    record Split(boolean[] fit) {
        static Split of(int rows, long seed) {
            SeededRandom random = new SeededRandom(seed);
            boolean[] fit = new boolean[rows];
            for (int r = 0; r < rows; r++) {
                fit[r] = random.nextDouble() >= 0.2;
            }
            return new Split(fit);
        }

        double[][] pick(double[][] rows, boolean fitting) {
            int count = 0;
            for (boolean f : fit) {
                if (f == fitting) {
                    count++;
                }
            }
            double[][] out = new double[count][];
            for (int r = 0, at = 0; r < rows.length; r++) {
                if (fit[r] == fitting) {
                    out[at++] = rows[r];
                }
            }
            return out;
        }
    }
}
