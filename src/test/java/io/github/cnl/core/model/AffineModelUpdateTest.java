package io.github.cnl.core.model;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.SeededRandom;
import java.util.Arrays;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import org.ejml.data.DMatrixRMaj;
import org.ejml.dense.row.factory.LinearSolverFactory_DDRM;
import org.ejml.interfaces.linsol.LinearSolverDense;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import org.junit.jupiter.params.provider.ValueSource;

class AffineModelUpdateTest {

    /** One update's arguments, drawn from a seed: a box, a model and situations in the box. */
    private record Case(double[] coefficients, double[][] xs, double[] ys, int count, double weight,
            double[] start, double[] end) {

        static Case random(int n, int m, long seed) {
            SeededRandom random = new SeededRandom(seed);
            double[] start = new double[n];
            double[] end = new double[n];
            for (int i = 0; i < n; i++) {
                double centre = random.nextDouble(-50, 50);
                double width = Math.pow(10, random.nextDouble(-3, 1.5));
                start[i] = centre - width * random.nextDouble();
                end[i] = start[i] + width;
            }
            double[] a = new double[n + 1];
            for (int i = 0; i <= n; i++) {
                a[i] = random.nextGaussian() * Math.pow(10, random.nextDouble(-2, 2));
            }
            double[][] xs = new double[m + random.nextInt(3)][n];
            double[] ys = new double[xs.length];
            for (int s = 0; s < xs.length; s++) {
                for (int i = 0; i < n; i++) {
                    xs[s][i] = start[i] + (end[i] - start[i]) * random.nextDouble();
                }
                ys[s] = random.nextGaussian() * 10;
            }
            double[] weights = {0.1, 0.1, 0.5, 1.0, random.nextDouble(0.01, 0.99), random.nextDouble(0.9, 1.0)};
            return new Case(a, xs, ys, m, weights[random.nextInt(weights.length)], start, end);
        }
    }

    // --- the paper's form is today's update, bit for bit -------------------------------------------------

    @Property(tries = 300, seed = "5101")
    void artificialSituations_areBitIdenticalToMillerLocalModel(@ForAll @IntRange(min = 1, max = 31) int n,
            @ForAll @IntRange(min = 1, max = 12) int m, @ForAll long seed) {
        Case c = Case.random(n, m, seed);
        SeededRandom todayRandom = new SeededRandom(seed + 1);
        SeededRandom leanRandom = new SeededRandom(seed + 1);
        MillerLocalModel today = new MillerLocalModel(c.coefficients());
        double[] lean = c.coefficients().clone();
        AffineModelUpdate update = new AffineModelUpdate(n, UpdateWeighting.ARTIFICIAL_SITUATIONS);
        // Three successive updates through the same instance, each from the model the last one left.
        for (int round = 0; round < 3; round++) {
            boolean expected = ReferenceUpdate.update(today, c.xs(), c.ys(), c.count(), c.weight(), c.start(), c.end(), todayRandom);
            assertEquals(expected, update.update(lean, c.xs(), c.ys(), c.count(), c.weight(), c.start(), c.end(),
                    leanRandom), "round " + round);
            assertArrayEquals(today.coefficients(), lean, 0.0, "round " + round);
            assertArrayEquals(todayRandom.state(), leanRandom.state(), "the same draws, round " + round);
        }
    }

    @Property(tries = 150, seed = "5103")
    void localModelUpdate_isBitIdenticalToTheModelsOwnUpdate(@ForAll @IntRange(min = 1, max = 31) int n,
            @ForAll @IntRange(min = 1, max = 12) int m, @ForAll @IntRange(min = 1, max = 4) int outputs,
            @ForAll long seed) {
        Case c = Case.random(n, m, seed);
        SeededRandom random = new SeededRandom(seed ^ 77);
        double[][] coefficients = new double[outputs][];
        double[][] ys = new double[c.xs().length][outputs];
        for (int k = 0; k < outputs; k++) {
            coefficients[k] = c.coefficients().clone();
            coefficients[k][0] += 3 * k;
            for (int s = 0; s < ys.length; s++) {
                ys[s][k] = c.ys()[s] * (k + 1) - k;
            }
        }
        LocalModel today = LocalModel.of(coefficients);
        LocalModel lean = LocalModel.of(coefficients);
        SeededRandom todayRandom = new SeededRandom(seed + 1);
        SeededRandom leanRandom = new SeededRandom(seed + 1);
        AffineModelUpdate update = new AffineModelUpdate(n, UpdateWeighting.ARTIFICIAL_SITUATIONS);
        for (int round = 0; round < 3; round++) {
            double weight = round == 0 ? c.weight() : 0.05 + 0.9 * random.nextDouble();
            int expected = ReferenceUpdate.update(today, c.xs(), ys, c.count(), weight, c.start(), c.end(), todayRandom);
            assertEquals(expected, update.update(lean, c.xs(), ys, c.count(), weight, c.start(), c.end(),
                    leanRandom), "round " + round);
            for (int k = 0; k < outputs; k++) {
                assertArrayEquals(today.coefficients(k), lean.coefficients(k), 0.0, "round " + round + " output " + k);
            }
            assertArrayEquals(todayRandom.state(), leanRandom.state(), "the same draws, round " + round);
        }
    }

    /**
     * The spread in units of the spans is the paper's where every span is 1, and scales with the data:
     * a problem rescaled by u on every perception, spans and all, gets the slopes divided by u.
     */
    @Test
    void spreadInSpans_isThePapersForUnitSpansAndFollowsARescaling() {
        double[] start = {0.2, -0.4};
        double[] end = {0.26, -0.3};
        double[][] xs = {{0.23, -0.35}};
        double[] ys = {1.5};
        double[] paper = {1, 2, -3};
        AffineModelUpdate plain = new AffineModelUpdate(2, UpdateWeighting.ARTIFICIAL_SITUATIONS);
        assertTrue(plain.update(paper, xs, ys, 1, 0.1, start, end, new SeededRandom(4)));
        AffineModelUpdate unit = new AffineModelUpdate(2, UpdateWeighting.ARTIFICIAL_SITUATIONS);
        unit.spreadUnits(new double[] {1, 1});
        double[] again = {1, 2, -3};
        assertTrue(unit.update(again, xs, ys, 1, 0.1, start, end, new SeededRandom(4)));
        assertArrayEquals(paper, again);

        double u = 1e-6;
        double[] scaled = {1, 2 / u, -3 / u};
        AffineModelUpdate spans = new AffineModelUpdate(2, UpdateWeighting.ARTIFICIAL_SITUATIONS);
        spans.spreadUnits(new double[] {u, u});
        assertTrue(spans.update(scaled, new double[][] {{0.23 * u, -0.35 * u}}, ys, 1, 0.1,
                new double[] {0.2 * u, -0.4 * u}, new double[] {0.26 * u, -0.3 * u}, new SeededRandom(4)));
        assertEquals(paper[0], scaled[0], 1e-6 * Math.abs(paper[0]) + 1e-9);
        assertEquals(paper[1], scaled[1] * u, 1e-6 * Math.abs(paper[1]) + 1e-9);
        assertEquals(paper[2], scaled[2] * u, 1e-6 * Math.abs(paper[2]) + 1e-9);
        assertThrows(IllegalArgumentException.class, () -> spans.spreadUnits(new double[] {1}));
    }

    @Test
    void localModelUpdate_refusesAModelOfAnotherDimension() {
        AffineModelUpdate update = new AffineModelUpdate(2, UpdateWeighting.ARTIFICIAL_SITUATIONS);
        LocalModel model = MillerLocalModel.constant(3, 1);
        SeededRandom random = new SeededRandom(1);
        long[] before = random.state();
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> update.update(model,
                new double[][] {{0, 0, 0}}, new double[][] {{1}}, 1, 0.1, new double[] {0, 0}, new double[] {1, 1},
                random));
        assertTrue(e.getMessage().contains("model must have 2 perceptions"), e.getMessage());
        assertArrayEquals(before, random.state());
        assertArrayEquals(new double[] {1, 0, 0, 0}, model.coefficients(0), 0.0);
    }

    @Test
    void artificialSituations_thatOverflow_failLikeMillerLocalModel() {
        double[] start = {-1, 2};
        double[] end = {1, 6};
        double[][] xs = {{1e300, 1e300}};
        MillerLocalModel today = new MillerLocalModel(new double[] {1, 2, 3});
        assertFalse(ReferenceUpdate.update(today, xs, new double[] {1e300}, 1, 0.5, start, end, new SeededRandom(1)));
        for (UpdateWeighting form : UpdateWeighting.values()) {
            double[] a = {1, 2, 3};
            assertFalse(new AffineModelUpdate(2, form).update(a, xs, new double[] {1e300}, 1, 0.5, start, end,
                    new SeededRandom(1)), form.name());
            assertArrayEquals(new double[] {1, 2, 3}, a, 0.0);
        }
    }

    // --- the row-weighted form ----------------------------------------------------------------------------

    @Property(tries = 200, seed = "5102")
    void rowWeights_fitTheFirstNPlus2DrawsAtOneAndTheSituationsAtTheirShare(
            @ForAll @IntRange(min = 1, max = 31) int n, @ForAll @IntRange(min = 1, max = 12) int m,
            @ForAll long seed) {
        Case c = Case.random(n, m, seed);
        SeededRandom random = new SeededRandom(seed + 1);
        SeededRandom replay = random.copy();
        double[] lean = c.coefficients().clone();
        AffineModelUpdate update = new AffineModelUpdate(n, UpdateWeighting.ROW_WEIGHTS);
        boolean ok = update.update(lean, c.xs(), c.ys(), c.count(), c.weight(), c.start(), c.end(), random);

        // The same rows by hand: n + 2 draws labelled by the old model at weight 1, the situations at
        // (n + 2) w / (m (1 - w)), capped at MAX_REPETITIONS; solved by Householder QR.
        int rows = n + 2 + m;
        assertEquals(rows, update.rows(m, c.weight()));
        double realWeight = c.weight() >= 1 ? MillerLocalModel.MAX_REPETITIONS
                : Math.min((n + 2) * c.weight() / (m * (1 - c.weight())), MillerLocalModel.MAX_REPETITIONS);
        double[][] x = new double[rows][];
        double[] y = new double[rows];
        double[] w = new double[rows];
        MillerLocalModel old = new MillerLocalModel(c.coefficients());
        for (int k = 0; k < n + 2; k++) {
            x[k] = new double[n];
            for (int i = 0; i < n; i++) {
                x[k][i] = (c.start()[i] + c.end()[i]) / 2
                        + Math.sqrt((c.end()[i] - c.start()[i]) / 10) * replay.nextGaussian();
            }
            y[k] = old.predict(x[k]);
            w[k] = 1;
        }
        for (int s = 0; s < m; s++) {
            x[n + 2 + s] = c.xs()[s];
            y[n + 2 + s] = c.ys()[s];
            w[n + 2 + s] = realWeight;
        }
        assertArrayEquals(replay.state(), random.state(), "exactly n + 2 artificial situations are drawn");
        double[] reference = weightedLeastSquares(x, y, w);
        assertTrue(ok);
        double[] fa = fitted(x, lean);
        double[] fr = fitted(x, reference);
        double scale = 0;
        for (double v : fr) {
            scale = Math.max(scale, Math.abs(v));
        }
        for (int k = 0; k < rows; k++) {
            assertEquals(fr[k], fa[k], 1e-8 * scale, "fitted value at row " + k);
        }
    }

    @Test
    void artificialSituations_moveTheFitAtTheCentreByAboutW() {
        // f = 0 on [-1, 1]^2; ten situations labelled 1, spread like the artificial ones: on average the
        // new fit at the centre is w, the fraction of the rows they make up.
        AffineModelUpdate update = new AffineModelUpdate(2, UpdateWeighting.ARTIFICIAL_SITUATIONS);
        for (double w : new double[] {0.1, 0.3, 0.5}) {
            assertEquals(w, meanAtCentre(update, w, 300, new SeededRandom(11)), 0.02, "w = " + w);
        }
    }

    @Test
    void rowWeights_moveTheFitAtTheCentreByMoreThanW() {
        // The documented difference between the forms: n + 2 artificial rows hold the old model less
        // firmly than N_a of them (about 0.19 against 0.10 at w = 0.1).
        AffineModelUpdate update = new AffineModelUpdate(2, UpdateWeighting.ROW_WEIGHTS);
        double mean = meanAtCentre(update, 0.1, 300, new SeededRandom(13));
        assertTrue(mean > 0.14 && mean < 0.24, "mean at the centre " + mean);
    }

    /** The mean over trials of the new fit at the centre, as in the test above. */
    static double meanAtCentre(AffineModelUpdate update, double w, int trials, SeededRandom random) {
        double sd = Math.sqrt(2.0 / 10);
        double mean = 0;
        double[][] xs = new double[10][2];
        double[] ys = new double[10];
        Arrays.fill(ys, 1);
        for (int t = 0; t < trials; t++) {
            for (double[] x : xs) {
                x[0] = sd * random.nextGaussian();
                x[1] = sd * random.nextGaussian();
            }
            double[] a = new double[3];
            assertTrue(update.update(a, xs, ys, xs.length, w, new double[] {-1, -1}, new double[] {1, 1}, random));
            mean += a[0] / trials;
        }
        return mean;
    }

    @ParameterizedTest
    @ValueSource(doubles = {0.05, 0.1, 0.3, 0.5, 0.9})
    void rowWeights_theSituationsMakeUpTheShareWOfTheFit(double w) {
        // Least squares with intercept: the weighted mean of the fitted values over the rows equals that of
        // the labels, here 0 for the artificial rows (the old model is f = 0) and 1 for the situations, so
        // it is exactly their share of the weight.
        AffineModelUpdate update = new AffineModelUpdate(2, UpdateWeighting.ROW_WEIGHTS);
        SeededRandom random = new SeededRandom(12);
        double[][] xs = new double[7][2];
        for (double[] x : xs) {
            x[0] = random.nextDouble(-1, 1);
            x[1] = random.nextDouble(-1, 1);
        }
        double[] ys = new double[7];
        Arrays.fill(ys, 1);
        SeededRandom replay = random.copy();
        double[] a = new double[3];
        assertTrue(update.update(a, xs, ys, 7, w, new double[] {-1, -1}, new double[] {1, 1}, random));
        double sd = Math.sqrt(2.0 / 10);
        double artificial = 0;
        for (int k = 0; k < 4; k++) {
            double x0 = sd * replay.nextGaussian();
            double x1 = sd * replay.nextGaussian();
            artificial += (a[0] + a[1] * x0 + a[2] * x1) / 4;
        }
        double real = 0;
        for (double[] x : xs) {
            real += (a[0] + a[1] * x[0] + a[2] * x[1]) / 7;
        }
        assertEquals(w, (1 - w) * artificial + w * real, 1e-12);
    }

    @Test
    void rows_countTheFitsRows() {
        AffineModelUpdate paper = new AffineModelUpdate(3, UpdateWeighting.ARTIFICIAL_SITUATIONS);
        AffineModelUpdate weighted = new AffineModelUpdate(3, UpdateWeighting.ROW_WEIGHTS);
        assertEquals(45 + 5, paper.rows(5, 0.1), "N_a = 5 * 0.9 / 0.1, each situation once");
        assertEquals(5 + 5, weighted.rows(5, 0.1));
        assertEquals(9, paper.artificialCount(1, 0.1));
        assertEquals(5, weighted.artificialCount(1, 0.1));
        AffineModelUpdate wide = new AffineModelUpdate(31, UpdateWeighting.ARTIFICIAL_SITUATIONS);
        assertEquals(33 + 4, wide.rows(1, 0.1), "n + 2 artificial situations, the situation 4 times");
    }

    // --- failures and bad input -------------------------------------------------------------------------------

    @ParameterizedTest
    @EnumSource(UpdateWeighting.class)
    void labelThatOverflows_failsAfterTheUsualDraws(UpdateWeighting form) {
        AffineModelUpdate update = new AffineModelUpdate(2, form);
        double[] a = {1, 1e308, 1e308};
        SeededRandom random = new SeededRandom(4);
        SeededRandom replay = random.copy();
        double[][] xs = {{30, 30}};
        assertFalse(update.update(a, xs, new double[] {1}, 1, 0.1, new double[] {20, 20}, new double[] {40, 40},
                random));
        assertArrayEquals(new double[] {1, 1e308, 1e308}, a, 0.0);
        for (int k = 0; k < 2 * update.artificialCount(1, 0.1); k++) {
            replay.nextGaussian();
        }
        assertArrayEquals(replay.state(), random.state());
    }

    @ParameterizedTest
    @ValueSource(ints = {0, 1, 2, 3, 4, 5, 6, 7, 8})
    void badInput_isRefusedBeforeAnythingIsDrawnOrChanged(int which) {
        AffineModelUpdate update = new AffineModelUpdate(2, UpdateWeighting.ROW_WEIGHTS);
        double[] a = {1, 2, 3};
        double[][] xs = {{0.5, 3}};
        double[] ys = {1};
        double[] start = {0, 2};
        double[] end = {1, 6};
        SeededRandom random = new SeededRandom(9);
        long[] before = random.state();
        Runnable call = switch (which) {
            case 0 -> () -> update.update(new double[2], xs, ys, 1, 0.1, start, end, random);
            case 1 -> () -> update.update(a, xs, ys, 0, 0.1, start, end, random);
            case 2 -> () -> update.update(a, xs, ys, 2, 0.1, start, end, random);
            case 3 -> () -> update.update(a, xs, ys, 1, 0, start, end, random);
            case 4 -> () -> update.update(a, xs, ys, 1, 1.5, start, end, random);
            case 5 -> () -> update.update(a, new double[][] {{0.5}}, ys, 1, 0.1, start, end, random);
            case 6 -> () -> update.update(a, xs, ys, 1, 0.1, new double[] {0}, end, random);
            case 7 -> () -> update.update(a, xs, ys, 1, 0.1, new double[] {2, 2}, end, random);
            default -> () -> update.update(a, xs, ys, 1, 0.1, start, new double[] {1, Double.NaN}, random);
        };
        String[] messages = {"coefficients must hold 3 values, got 2", "count must be >= 1, got 0",
            "count must be at most the 1 situations given, got 2", "weight must be in (0, 1], got 0.0",
            "weight must be in (0, 1], got 1.5", "xs[0] must hold 2 perceptions, got 1",
            "start and end must hold 2 values, got 1 and 2", "range 0 must be finite with start <= end, got [2.0, 1.0]",
            "range 1 must be finite with start <= end, got [2.0, NaN]"};
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, call::run);
        assertTrue(e.getMessage().contains(messages[which]), e.getMessage());
        assertArrayEquals(new double[] {1, 2, 3}, a, 0.0);
        assertArrayEquals(before, random.state());
    }

    @Test
    void constructor_refusesANullWeighting() {
        assertThrows(NullPointerException.class, () -> new AffineModelUpdate(2, null));
        assertThrows(IllegalArgumentException.class, () -> new AffineModelUpdate(0, UpdateWeighting.ROW_WEIGHTS));
    }

    // --- helpers -------------------------------------------------------------------------------------------------

    private static double[] weightedLeastSquares(double[][] x, double[] y, double[] w) {
        int rows = x.length;
        int p = x[0].length + 1;
        DMatrixRMaj lhs = new DMatrixRMaj(rows, p);
        DMatrixRMaj rhs = new DMatrixRMaj(rows, 1);
        for (int k = 0; k < rows; k++) {
            double s = Math.sqrt(w[k]);
            lhs.set(k, 0, s);
            for (int i = 1; i < p; i++) {
                lhs.set(k, i, s * x[k][i - 1]);
            }
            rhs.set(k, 0, s * y[k]);
        }
        LinearSolverDense<DMatrixRMaj> qr = LinearSolverFactory_DDRM.leastSquares(rows, p);
        assertTrue(qr.setA(lhs));
        DMatrixRMaj solution = new DMatrixRMaj(p, 1);
        qr.solve(rhs, solution);
        return solution.getData();
    }

    private static double[] fitted(double[][] x, double[] a) {
        double[] v = new double[x.length];
        for (int k = 0; k < x.length; k++) {
            v[k] = a[0];
            for (int i = 1; i < a.length; i++) {
                v[k] += a[i] * x[k][i - 1];
            }
        }
        return v;
    }
}
