package io.github.cnl.reach;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.SeededRandom;
import java.util.ArrayList;
import java.util.List;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;

/** The least-change multi-secant update: exact through each observation, and changing nothing else. */
class SecantCorrectionTest {

    @Property(tries = 60, seed = "2417")
    void corrected_isExactThroughEachObservation_andLeastChange(@ForAll @IntRange(min = 1, max = 8) int n,
            @ForAll @IntRange(min = 1, max = 8) int observations, @ForAll long seed) {
        SeededRandom rng = new SeededRandom(seed);
        int d = 2;
        double[][] prior = random(rng, d, n);
        double[][] truth = random(rng, d, n);
        List<double[]> postures = new ArrayList<>();
        List<double[]> positions = new ArrayList<>();
        double[] base = new double[n];
        for (int j = 0; j < n; j++) {
            base[j] = rng.nextDouble() - 0.5;
        }
        postures.add(base);
        positions.add(new double[] {1, 2});
        for (int i = 0; i < observations; i++) {
            double[] t = new double[n];
            for (int j = 0; j < n; j++) {
                t[j] = base[j] + 0.3 * rng.nextGaussian();
            }
            double[] x = {1, 2};
            for (int a = 0; a < d; a++) {
                for (int j = 0; j < n; j++) {
                    x[a] += truth[a][j] * (t[j] - base[j]);
                }
            }
            postures.add(t);
            positions.add(x);
        }
        double[][] corrected = SecantCorrection.corrected(prior, postures, positions, 0);
        double[] probe = new double[n];
        for (int j = 0; j < n; j++) {
            probe[j] = rng.nextGaussian();
        }
        double[] away = SecantCorrection.unobserved(probe, postures, 0);
        for (int a = 0; a < d; a++) {
            double change = 0;
            for (int j = 0; j < n; j++) {
                change += (corrected[a][j] - prior[a][j]) * away[j];
            }
            assertEquals(0, change, 1e-8, "the correction acts only along observed directions");
        }
        if (observations <= n) {
            for (int i = 1; i < postures.size(); i++) {
                for (int a = 0; a < d; a++) {
                    double predicted = positions.get(0)[a];
                    for (int j = 0; j < n; j++) {
                        predicted += corrected[a][j] * (postures.get(i)[j] - base[j]);
                    }
                    assertEquals(positions.get(i)[a], predicted, 1e-7, "observation " + i);
                }
            }
        } else {
            // More observations than joints, all from one linear map: the fit recovers it.
            for (int a = 0; a < d; a++) {
                for (int j = 0; j < n; j++) {
                    assertEquals(truth[a][j], corrected[a][j], 1e-6);
                }
            }
        }
    }

    @Property(tries = 40, seed = "918")
    void aPriorsSupport_keepsNearlyDependentCurvedChordsFromBlowingTheCorrectionUp(
            @ForAll @IntRange(min = 4, max = 8) int n, @ForAll long seed) {
        // x = A θ + ½ θᵀ H θ per coordinate: steps along nearly one direction, each with a tiny
        // independent part, whose chords disagree through the curvature.
        SeededRandom rng = new SeededRandom(seed);
        int d = 2;
        double[][] a = random(rng, d, n);
        double[][][] h = new double[d][][];
        for (int c = 0; c < d; c++) {
            h[c] = random(rng, n, n);
        }
        double[] direction = new double[n];
        for (int j = 0; j < n; j++) {
            direction[j] = rng.nextGaussian();
        }
        List<double[]> postures = new ArrayList<>();
        List<double[]> positions = new ArrayList<>();
        postures.add(new double[n]);
        positions.add(new double[d]);
        for (int i = 0; i < 4; i++) {
            double length = 0.05 * (i + 1);
            double[] t = new double[n];
            for (int j = 0; j < n; j++) {
                t[j] = length * direction[j] + 1e-6 * rng.nextGaussian();
            }
            double[] x = new double[d];
            for (int c = 0; c < d; c++) {
                for (int j = 0; j < n; j++) {
                    x[c] += a[c][j] * t[j];
                    for (int k = 0; k < n; k++) {
                        x[c] += 0.5 * h[c][j][k] * t[j] * t[k];
                    }
                }
            }
            postures.add(t);
            positions.add(x);
        }
        double[][] exact = SecantCorrection.corrected(a, postures, positions, 0);
        double[][] weighed = SecantCorrection.corrected(a, postures, positions, 0, 1.0);
        double scale = frobenius(a, new double[d][n]);
        assertTrue(frobenius(exact, a) > 100 * scale, "without a support the chords' curvature blows the correction up");
        assertTrue(frobenius(weighed, a) < scale, "with one it stays of the Jacobian's size: " + frobenius(weighed, a));
    }

    private static double frobenius(double[][] x, double[][] y) {
        double s = 0;
        for (int i = 0; i < x.length; i++) {
            for (int j = 0; j < x[0].length; j++) {
                s += (x[i][j] - y[i][j]) * (x[i][j] - y[i][j]);
            }
        }
        return Math.sqrt(s);
    }

    private static double[][] random(SeededRandom rng, int rows, int cols) {
        double[][] m = new double[rows][cols];
        for (double[] row : m) {
            for (int j = 0; j < cols; j++) {
                row[j] = 10 * rng.nextGaussian();
            }
        }
        return m;
    }
}
