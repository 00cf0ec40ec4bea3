package io.github.cnl.reach;

import io.github.cnl.core.model.Cholesky;
import java.util.Arrays;

/**
 * A weighted local affine fit of values on joint-space offsets, for the slopes only. Given points
 * Δ<sub>k</sub> (offsets from the query posture, radians), values v<sub>k</sub> (one per output
 * row), weights w<sub>k</sub> &gt; 0 and, optionally, slope vectors g<sub>k</sub> that some points
 * already hold, it finds for each row the intercept a and the slopes s minimising
 * Σ w<sub>k</sub> (v<sub>k</sub> − a − s·Δ<sub>k</sub>)² + β Σ<sub>k sloped</sub> w<sub>k</sub>
 * |s − g<sub>k</sub>|² + r |s|². The intercept is not penalised, so the fit works on weighted
 * centred offsets; the ridge r (rad²) keeps the system definite when there are fewer points than
 * joints and pulls the slopes the data do not determine towards 0. With β = 0 it is a weighted
 * ridge regression; as β grows, it tends to the weighted mean of the g<sub>k</sub>. All rows share
 * one factorisation.
 *
 * <p>Scratch arrays are reused: one instance per thread.
 */
final class WeightedAffineFit {

    private final int n;
    private final int rows;
    private final double[][] offsets;
    private final double[][] values;
    private final double[] weights;
    private final double[][][] slopes;
    private final double[][] normal;
    private final double[][] rhs;
    private final double[] mean;
    private final double[] meanValue;
    private int count;

    /**
     * @param joints the number of joints n
     * @param rows the number of output rows fitted together
     * @param capacity the largest number of points of a fit
     */
    WeightedAffineFit(int joints, int rows, int capacity) {
        this.n = joints;
        this.rows = rows;
        this.offsets = new double[capacity][joints];
        this.values = new double[capacity][rows];
        this.weights = new double[capacity];
        this.slopes = new double[capacity][][];
        this.normal = new double[joints][joints];
        this.rhs = new double[rows][joints];
        this.mean = new double[joints];
        this.meanValue = new double[rows];
    }

    /** @return the largest number of points of a fit */
    int capacity() {
        return weights.length;
    }

    /** Forgets the points of the previous fit. */
    void clear() {
        count = 0;
    }

    /** @return the array to write the next point's offset into, n values (then call {@link #add}) */
    double[] nextOffset() {
        return offsets[count];
    }

    /** @return the array to write the next point's values into, one per row (then call {@link #add}) */
    double[] nextValues() {
        return values[count];
    }

    /**
     * Adds the point whose offset and values were written into {@link #nextOffset()} and
     * {@link #nextValues()}.
     *
     * @param weight its weight, &gt; 0
     * @param slope the slope vectors it holds, one row of n per output row, per radian; or null
     *     (kept by reference until the fit)
     */
    void add(double weight, double[][] slope) {
        weights[count] = weight;
        slopes[count] = slope;
        count++;
    }

    /** @return the number of points added since {@link #clear()} */
    int count() {
        return count;
    }

    /**
     * Solves for the slopes of every row. The offsets are centred in place.
     *
     * @param ridge r &gt; 0, rad²
     * @param beta β &ge; 0, rad²; only points with slopes take part in that term
     * @param out receives the slopes, one row of n per output row (modified)
     * @return false if the system could not be solved (then {@code out} is all 0)
     */
    boolean solve(double ridge, double beta, double[][] out) {
        double totalWeight = 0;
        Arrays.fill(mean, 0);
        Arrays.fill(meanValue, 0);
        for (int k = 0; k < count; k++) {
            double w = weights[k];
            totalWeight += w;
            double[] d = offsets[k];
            for (int j = 0; j < n; j++) {
                mean[j] += w * d[j];
            }
            for (int r = 0; r < rows; r++) {
                meanValue[r] += w * values[k][r];
            }
        }
        for (int j = 0; j < n; j++) {
            mean[j] /= totalWeight;
        }
        for (int r = 0; r < rows; r++) {
            meanValue[r] /= totalWeight;
            Arrays.fill(rhs[r], 0);
        }
        for (double[] row : normal) {
            Arrays.fill(row, 0);
        }
        double diagonal = ridge;
        for (int k = 0; k < count; k++) {
            double w = weights[k];
            double[] d = offsets[k];
            for (int j = 0; j < n; j++) {
                d[j] -= mean[j];
            }
            for (int i = 0; i < n; i++) {
                double wi = w * d[i];
                double[] row = normal[i];
                for (int j = 0; j <= i; j++) {
                    row[j] += wi * d[j];
                }
            }
            for (int r = 0; r < rows; r++) {
                double dv = w * (values[k][r] - meanValue[r]);
                double[] b = rhs[r];
                for (int i = 0; i < n; i++) {
                    b[i] += dv * d[i];
                }
            }
            if (slopes[k] != null && beta > 0) {
                double wb = beta * w;
                diagonal += wb;
                for (int r = 0; r < rows; r++) {
                    double[] g = slopes[k][r];
                    double[] b = rhs[r];
                    for (int i = 0; i < n; i++) {
                        b[i] += wb * g[i];
                    }
                }
            }
        }
        for (int i = 0; i < n; i++) {
            normal[i][i] += diagonal;
        }
        boolean solved = Cholesky.solve(normal, n, rhs, rows);
        for (int r = 0; r < rows; r++) {
            if (solved) {
                System.arraycopy(rhs[r], 0, out[r], 0, n);
            } else {
                Arrays.fill(out[r], 0);
            }
        }
        return solved;
    }
}
