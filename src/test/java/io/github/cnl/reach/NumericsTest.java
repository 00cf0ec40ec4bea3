package io.github.cnl.reach;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.core.model.Cholesky;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/** The small numeric helpers of the package: Cholesky, the weighted fit, the damped step, the selection. */
class NumericsTest {

    @Test
    void cholesky_solvesASymmetricPositiveDefiniteSystem() {
        double[][] a = {{4, 0, 0}, {2, 5, 0}, {-2, 1, 6}};
        double[][] b = {{2, 6, 9}};
        double[] x = {0.5, 1, 1.5};
        // b = A x with A symmetric: rows (4,2,-2), (2,5,1), (-2,1,6)
        b[0] = new double[] {4 * x[0] + 2 * x[1] - 2 * x[2], 2 * x[0] + 5 * x[1] + x[2], -2 * x[0] + x[1] + 6 * x[2]};
        assertTrue(Cholesky.solve(a, 3, b, 1));
        assertArrayEquals(x, b[0], 1e-12);
    }

    @Test
    void cholesky_refusesAnIndefiniteMatrix() {
        double[][] a = {{1, 0}, {2, 1}};
        assertFalse(Cholesky.solve(a, 2, new double[][] {{1, 1}}, 1));
    }

    @Test
    void weightedFit_recoversTheSlopesOfAnAffineFunction() {
        int n = 4;
        SeededRandom rng = new SeededRandom(11);
        double[][] slopes = {{1.5, -2, 0.25, 3}, {-1, 0.5, 2, 0}};
        WeightedAffineFit fit = new WeightedAffineFit(n, 2, 12);
        fit.clear();
        for (int k = 0; k < 12; k++) {
            double[] offset = fit.nextOffset();
            for (int j = 0; j < n; j++) {
                offset[j] = rng.nextGaussian();
            }
            double[] values = fit.nextValues();
            for (int r = 0; r < 2; r++) {
                values[r] = 7 * r - 3;
                for (int j = 0; j < n; j++) {
                    values[r] += slopes[r][j] * offset[j];
                }
            }
            fit.add(0.2 + rng.nextDouble(), null);
        }
        double[][] out = new double[2][n];
        assertTrue(fit.solve(1e-12, 0, out));
        assertArrayEquals(slopes[0], out[0], 1e-9);
        assertArrayEquals(slopes[1], out[1], 1e-9);
    }

    @Test
    void weightedFit_withAStrongSlopePrior_tendsToTheMeanOfThePointsSlopes() {
        WeightedAffineFit fit = new WeightedAffineFit(2, 1, 3);
        fit.clear();
        double[][] offsets = {{1, 0}, {0, 1}, {-1, -1}};
        double[][][] given = {{{1, 2}}, {{3, 4}}, null};
        for (int k = 0; k < 3; k++) {
            System.arraycopy(offsets[k], 0, fit.nextOffset(), 0, 2);
            fit.nextValues()[0] = 10 * k;
            fit.add(1, given[k]);
        }
        double[][] out = new double[1][2];
        assertTrue(fit.solve(1e-9, 1e9, out));
        assertArrayEquals(new double[] {2, 3}, out[0], 1e-6);
    }

    @Test
    void dampedStep_isTheDampedLeastSquaresSolution_withTheDampingFadingWithTheError() {
        double[][] j = {{1, 2, 0}, {0, 1, 3}};
        double[] e = {0.5, -0.25};
        double lambda = 2;
        double mu2 = Math.min(lambda * lambda, lambda * Vectors.norm(e));
        double[] step = new double[3];
        new DampedStep(3, 2).step(j, e, lambda, step);
        // Δθ minimises |e − J Δθ|² + μ² |Δθ|²: its gradient vanishes, Jᵀ (J Δθ − e) + μ² Δθ = 0.
        double[] r = {j[0][0] * step[0] + j[0][1] * step[1] - e[0], j[1][1] * step[1] + j[1][2] * step[2] - e[1]};
        for (int c = 0; c < 3; c++) {
            assertEquals(0, j[0][c] * r[0] + j[1][c] * r[1] + mu2 * step[c], 1e-12);
        }
    }

    @Test
    void shrink_keepsAnExactStepWhole_andNeverExpectsWorseThanTheStart() {
        double[][] j = {{2, 0}, {0, 1}};
        double[] e = {1, 1};
        double[] exact = {0.5, 1};
        double[] result = DampedStep.shrink(j, e, 0, exact);
        assertEquals(1, result[0]);
        assertEquals(0, result[1], 1e-15);
        for (double rho : new double[] {0.1, 0.5, 1, 3, 100}) {
            double[] step = {0.5, 1};
            double[] r = DampedStep.shrink(j, e, rho, step);
            assertEquals(1 / (1 + rho * rho), r[0], 1e-12);
            assertTrue(r[1] <= Vectors.norm(e), "rho " + rho);
            assertEquals(0.5 * r[0], step[0], 1e-15);
        }
        double[] away = {-0.5, -1};
        assertEquals(0, DampedStep.shrink(j, e, 0.5, away)[0]);
        assertArrayEquals(new double[] {0, 0}, away, 0);
    }

    @Test
    void selection_keepsTheKNearestInOrder_earlierOnATie() {
        NearestSelection s = new NearestSelection(3);
        s.reset(3);
        double[] d = {5, 1, 3, 1, 0.5, 7};
        for (int i = 0; i < d.length; i++) {
            s.offer(d[i], i);
        }
        assertEquals(3, s.size());
        assertEquals(4, s.index(0));
        assertEquals(1, s.index(1));
        assertEquals(3, s.index(2));
    }

    @Test
    void unobserved_removesTheObservedDirections() {
        List<double[]> postures = new ArrayList<>();
        postures.add(new double[] {0, 0, 0});
        postures.add(new double[] {1, 0, 0});
        postures.add(new double[] {1, 1, 0});
        double[] u = SecantCorrection.unobserved(new double[] {2, 3, 4}, postures, 0);
        assertArrayEquals(new double[] {0, 0, 4}, u, 1e-12);
    }
}
