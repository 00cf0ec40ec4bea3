package io.github.cnl.core.model;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.core.model.RandomDesigns.Deficiency;
import io.github.cnl.core.model.RandomDesigns.Design;
import java.lang.reflect.Method;
import java.util.Arrays;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import org.apache.commons.math3.stat.regression.MillerUpdatingRegression;
import org.apache.commons.math3.util.Precision;
import org.ejml.data.DMatrixRMaj;
import org.ejml.dense.row.factory.LinearSolverFactory_DDRM;
import org.ejml.interfaces.linsol.LinearSolverDense;
import org.junit.jupiter.api.Test;

class WeightedMillerRegressionTest {

    /** Rows in [n + 2, 200] from any pick. */
    private static int rows(int n, int pick) {
        return n + 2 + pick % (199 - n);
    }

    private static double[] fitted(Design design, double[] a) {
        double[] v = new double[design.x().length];
        for (int k = 0; k < v.length; k++) {
            v[k] = a[0];
            for (int i = 0; i < design.dimension(); i++) {
                v[k] += a[i + 1] * design.x()[k][i];
            }
        }
        return v;
    }

    private static double maxAbs(double[] v) {
        double m = 0;
        for (double e : v) {
            m = Math.max(m, Math.abs(e));
        }
        return m;
    }

    // --- bit-identity with Commons Math ---------------------------------------------------------------

    @Test
    void tolerance_isCommonsMathsDefault() {
        assertEquals(Precision.EPSILON, WeightedMillerRegression.EPSILON, 0.0);
    }

    private static final Method SMART_ADD;
    private static final MillerUpdatingRegression SMART_ADD_OWNER =
            new MillerUpdatingRegression(1, true);

    static {
        try {
            SMART_ADD = MillerUpdatingRegression.class
                    .getDeclaredMethod("smartAdd", double.class, double.class);
            SMART_ADD.setAccessible(true);
        } catch (ReflectiveOperationException e) {
            throw new ExceptionInInitializerError(e);
        }
    }

    private static void assertSameSum(double a, double b) {
        double expected;
        try {
            expected = (double) SMART_ADD.invoke(SMART_ADD_OWNER, a, b);
        } catch (ReflectiveOperationException e) {
            throw new AssertionError(e);
        }
        assertEquals(Double.doubleToRawLongBits(expected), Double.doubleToRawLongBits(
                WeightedMillerRegression.guardedAdd(a, b)), () -> "guardedAdd(" + a + ", " + b + ")");
    }

    @Test
    void guardedAdd_answersAsCommonsMathsSmartAdd_onEdgeValues() {
        double t = WeightedMillerRegression.EPSILON;
        double[] values = {0.0, -0.0, 1.0, -1.0, Math.nextUp(1.0), 3.0, t, -t, Math.nextUp(t), Math.nextDown(t),
            Double.MIN_VALUE, Double.MIN_NORMAL, Double.MAX_VALUE, -Double.MAX_VALUE, Double.NaN,
            Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY, 1e-300, 1e300};
        for (double a : values) {
            for (double b : values) {
                assertSameSum(a, b);
            }
        }
    }

    @Property(tries = 3000, seed = "4105")
    void guardedAdd_answersAsCommonsMathsSmartAdd(@ForAll long bitsA, @ForAll long bitsB,
            @ForAll @IntRange(min = 0, max = 3) int mode) {
        double a = Double.longBitsToDouble(bitsA);
        double b = switch (mode) {
            case 0 -> Double.longBitsToDouble(bitsB);
            // Around the threshold, where the addend is dropped or kept.
            case 1 -> a * WeightedMillerRegression.EPSILON * (1 + (bitsB % 5) * 0x1.0p-52);
            case 2 -> -a * WeightedMillerRegression.EPSILON * (1 - (bitsB % 5) * 0x1.0p-52);
            default -> (bitsB & 1) == 0 ? a : -a;
        };
        assertSameSum(a, b);
        assertSameSum(b, a);
    }

    @Property(tries = 300, seed = "4101")
    void unitWeights_giveCommonsMathsEstimatesBitForBit(@ForAll @IntRange(min = 1, max = 31) int n,
            @ForAll @IntRange(min = 0, max = 10_000) int pick, @ForAll long seed) {
        Design design = RandomDesigns.random(n, rows(n, pick), seed);
        assertArrayEquals(RandomDesigns.commonsMath(design), RandomDesigns.lean(design), 0.0);
    }

    @Property(tries = 300, seed = "4102")
    void rankDeficientDesigns_giveCommonsMathsEstimatesBitForBit_NaNIncluded(
            @ForAll @IntRange(min = 2, max = 31) int n, @ForAll @IntRange(min = 0, max = 10_000) int pick,
            @ForAll long seed, @ForAll Deficiency kind) {
        Design design = RandomDesigns.deficient(n, rows(n, pick), seed, kind);
        double[] reference = RandomDesigns.commonsMath(design);
        assertArrayEquals(reference, RandomDesigns.lean(design), 0.0);

        // fit() succeeds exactly when every one of those estimates is finite, and then gives them.
        WeightedMillerRegression regression = new WeightedMillerRegression(n);
        for (int k = 0; k < design.x().length; k++) {
            regression.addRow(design.x()[k], 0, design.y()[k]);
        }
        double[] target = new double[n + 1];
        Arrays.fill(target, 7.0);
        boolean finite = Arrays.stream(reference).allMatch(Double::isFinite);
        assertEquals(finite, regression.fit(target));
        if (finite) {
            assertArrayEquals(reference, target, 0.0);
        } else {
            double[] untouched = new double[n + 1];
            Arrays.fill(untouched, 7.0);
            assertArrayEquals(untouched, target, 0.0);
        }
    }

    @Test
    void duplicateColumn_isNaNInBoth_andTheFitIsRefused() {
        // x2 = x1 exactly: Commons Math returns NaN for the dependent column and does not throw.
        double[][] x = {{1, 1, 0}, {2, 2, 1}, {3, 3, -1}, {4, 4, 2}, {5, 5, 0}, {6, 6, 1}};
        double[] y = {1, 3, 2, 5, 4, 6};
        Design design = new Design(x, y);
        double[] reference = RandomDesigns.commonsMath(design);
        assertTrue(Double.isNaN(reference[2]), Arrays.toString(reference));
        assertArrayEquals(reference, RandomDesigns.lean(design), 0.0);

        WeightedMillerRegression regression = new WeightedMillerRegression(3);
        for (int k = 0; k < x.length; k++) {
            regression.addRow(x[k], 0, y[k]);
        }
        double[] target = {9, 9, 9, 9};
        assertFalse(regression.fit(target));
        assertArrayEquals(new double[] {9, 9, 9, 9}, target, 0.0);
    }

    // --- weights ---------------------------------------------------------------------------------------

    @Property(tries = 200, seed = "4103")
    void weightK_equalsTheRowRepeatedKTimes(@ForAll @IntRange(min = 1, max = 31) int n,
            @ForAll @IntRange(min = 0, max = 10_000) int pick, @ForAll long seed) {
        int rows = n + 2 + pick % 40;
        SeededRandom random = new SeededRandom(seed ^ 0x5DEECE66DL);
        for (boolean offsets : new boolean[] {false, true}) {
            Design design = RandomDesigns.random(n, rows, seed, offsets);
            WeightedMillerRegression repeated = new WeightedMillerRegression(n);
            WeightedMillerRegression weighted = new WeightedMillerRegression(n);
            for (int k = 0; k < rows; k++) {
                int times = 1 + random.nextInt(10);
                for (int t = 0; t < times; t++) {
                    repeated.addRow(design.x()[k], 0, design.y()[k]);
                }
                weighted.addRow(design.x()[k], 0, design.y()[k], times);
            }
            double[] a = new double[n + 1];
            double[] b = new double[n + 1];
            assertTrue(repeated.fit(a));
            assertTrue(weighted.fit(b));
            // Relative to the size of the fit: the fitted values at every row agree to 1e-12 of the
            // largest, and (when the columns are centred, so that the intercept is well conditioned)
            // so does each coefficient times the largest magnitude of its column.
            double scale = maxAbs(fitted(design, a));
            double[] fa = fitted(design, a);
            double[] fb = fitted(design, b);
            for (int k = 0; k < rows; k++) {
                assertEquals(fa[k], fb[k], 1e-12 * scale, "fitted value at row " + k);
            }
            if (!offsets) {
                for (int i = 0; i <= n; i++) {
                    double column = 1;
                    if (i > 0) {
                        column = 0;
                        for (double[] row : design.x()) {
                            column = Math.max(column, Math.abs(row[i - 1]));
                        }
                    }
                    assertEquals(a[i] * column, b[i] * column, 1e-12 * scale, "coefficient " + i);
                }
            }
        }
    }

    @Property(tries = 200, seed = "4104")
    void realWeights_giveTheWeightedLeastSquaresSolution(@ForAll @IntRange(min = 1, max = 31) int n,
            @ForAll @IntRange(min = 0, max = 10_000) int pick, @ForAll long seed) {
        int rows = n + 2 + pick % 60;
        Design design = RandomDesigns.random(n, rows, seed, false);
        SeededRandom random = new SeededRandom(~seed);
        double[] w = new double[rows];
        WeightedMillerRegression regression = new WeightedMillerRegression(n);
        for (int k = 0; k < rows; k++) {
            w[k] = Math.pow(10, random.nextDouble(-3, 3));
            regression.addRow(design.x()[k], 0, design.y()[k], w[k]);
        }
        double[] a = new double[n + 1];
        assertTrue(regression.fit(a));

        // Reference: Householder QR of diag(sqrt w) [1 X] against diag(sqrt w) y.
        DMatrixRMaj lhs = new DMatrixRMaj(rows, n + 1);
        DMatrixRMaj rhs = new DMatrixRMaj(rows, 1);
        for (int k = 0; k < rows; k++) {
            double s = Math.sqrt(w[k]);
            lhs.set(k, 0, s);
            for (int i = 0; i < n; i++) {
                lhs.set(k, i + 1, s * design.x()[k][i]);
            }
            rhs.set(k, 0, s * design.y()[k]);
        }
        LinearSolverDense<DMatrixRMaj> qr = LinearSolverFactory_DDRM.leastSquares(rows, n + 1);
        assertTrue(qr.setA(lhs));
        DMatrixRMaj solution = new DMatrixRMaj(n + 1, 1);
        qr.solve(rhs, solution);
        double[] fa = fitted(design, a);
        double[] fr = fitted(design, solution.getData());
        double scale = maxAbs(fr);
        for (int k = 0; k < rows; k++) {
            assertEquals(fr[k], fa[k], 1e-9 * scale, "fitted value at row " + k);
        }
    }

    @Test
    void scalingEveryWeight_leavesTheFitUnchanged() {
        Design design = RandomDesigns.random(4, 30, 99, true);
        double[] unit = RandomDesigns.lean(design);
        WeightedMillerRegression regression = new WeightedMillerRegression(4);
        for (int k = 0; k < 30; k++) {
            regression.addRow(design.x()[k], 0, design.y()[k], 0.037);
        }
        double[] scaled = new double[5];
        assertTrue(regression.fit(scaled));
        double[] fu = fitted(design, unit);
        double[] fs = fitted(design, scaled);
        for (int k = 0; k < 30; k++) {
            assertEquals(fu[k], fs[k], 1e-12 * maxAbs(fu));
        }
    }

    // --- certified data ---------------------------------------------------------------------------------

    private static void assertCertified(String resource, int dimension, int observations) {
        NistDataset data = NistDataset.load(resource);
        assertEquals(dimension + 1, data.certified().length);
        assertEquals(observations, data.y().length);
        double[] a = RandomDesigns.lean(new Design(data.x(), data.y()));
        for (int i = 0; i < a.length; i++) {
            double c = data.certified()[i];
            // 12 of the 15 significant digits NIST certifies (measured: 13.3 or more on both sets).
            assertEquals(c, a[i], 1e-12 * Math.abs(c), resource + " B" + i);
        }
    }

    @Test
    void longley_matchesNistsCertifiedEstimates() {
        assertCertified("nist-longley.txt", 6, 16);
    }

    @Test
    void norris_matchesNistsCertifiedEstimates() {
        assertCertified("nist-norris.txt", 1, 36);
    }

    @Test
    void longley_eachRowOnceAtWeightTwo_matchesTheCertifiedEstimates() {
        NistDataset data = NistDataset.load("nist-longley.txt");
        WeightedMillerRegression regression = new WeightedMillerRegression(6);
        for (int k = 0; k < data.y().length; k++) {
            regression.addRow(data.x()[k], 0, data.y()[k], 2.0);
        }
        double[] a = new double[7];
        assertTrue(regression.fit(a));
        for (int i = 0; i < a.length; i++) {
            assertEquals(data.certified()[i], a[i], 1e-12 * Math.abs(data.certified()[i]), "B" + i);
        }
    }

    // --- reuse and reading rows ----------------------------------------------------------------------------

    @Test
    void clear_makesTheInstanceAsNew() {
        Design first = RandomDesigns.random(5, 40, 1, true);
        Design second = RandomDesigns.random(5, 25, 2, true);
        WeightedMillerRegression reused = new WeightedMillerRegression(5);
        for (int k = 0; k < 40; k++) {
            reused.addRow(first.x()[k], 0, first.y()[k], 1 + k % 3);
        }
        reused.fit(new double[6]);
        reused.clear();
        assertEquals(0, reused.rows());
        for (int k = 0; k < 25; k++) {
            reused.addRow(second.x()[k], 0, second.y()[k]);
        }
        double[] a = new double[6];
        reused.estimates(a);
        assertArrayEquals(RandomDesigns.lean(second), a, 0.0);
    }

    @Test
    void addRow_readsTheRowAtItsOffset() {
        Design design = RandomDesigns.random(3, 12, 5, true);
        double[] packed = new double[2 + 3 * 12];
        for (int k = 0; k < 12; k++) {
            System.arraycopy(design.x()[k], 0, packed, 2 + 3 * k, 3);
        }
        double[] before = packed.clone();
        WeightedMillerRegression regression = new WeightedMillerRegression(3);
        for (int k = 0; k < 12; k++) {
            regression.addRow(packed, 2 + 3 * k, design.y()[k]);
        }
        assertArrayEquals(before, packed, 0.0, "the caller's array is not modified");
        double[] a = new double[4];
        regression.estimates(a);
        assertArrayEquals(RandomDesigns.lean(design), a, 0.0);
    }

    // --- bad input -------------------------------------------------------------------------------------------

    @Test
    void constructor_dimensionOutOfRange_isRefused() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> new WeightedMillerRegression(0));
        assertTrue(e.getMessage().contains("dimension must be in [1, 10000], got 0"), e.getMessage());
        assertThrows(IllegalArgumentException.class,
                () -> new WeightedMillerRegression(WeightedMillerRegression.MAX_DIMENSION + 1));
    }

    @Test
    void addRow_badInput_isRefusedAndChangesNothing() {
        Design design = RandomDesigns.random(2, 10, 8, true);
        WeightedMillerRegression regression = new WeightedMillerRegression(2);
        for (int k = 0; k < 10; k++) {
            regression.addRow(design.x()[k], 0, design.y()[k]);
        }
        double[] ok = {1, 2};
        assertMessage(() -> regression.addRow(ok, 1, 0), "offset must be in [0, 0]");
        assertMessage(() -> regression.addRow(ok, -1, 0), "offset must be in [0, 0]");
        assertMessage(() -> regression.addRow(new double[] {1}, 0, 0), "x must hold at least 2 regressors, got an array of 1");
        assertMessage(() -> regression.addRow(new double[] {1, Double.NaN}, 0, 0), "regressor 1 must be finite");
        assertMessage(() -> regression.addRow(ok, 0, Double.POSITIVE_INFINITY), "y must be finite");
        for (double w : new double[] {0, -1, Double.NaN, Double.POSITIVE_INFINITY}) {
            assertMessage(() -> regression.addRow(ok, 0, 0, w), "weight must be finite and > 0, got " + w);
        }
        assertThrows(NullPointerException.class, () -> regression.addRow(null, 0, 0));
        assertEquals(10, regression.rows());
        double[] a = new double[3];
        regression.estimates(a);
        assertArrayEquals(RandomDesigns.lean(design), a, 0.0);
    }

    @Test
    void fit_tooFewRows_isRefusedAndLeavesTheTarget() {
        WeightedMillerRegression regression = new WeightedMillerRegression(2);
        double[][] x = {{0, 1}, {1, 0}, {1, 1}};
        for (int k = 0; k < 3; k++) {
            regression.addRow(x[k], 0, k, 10);
        }
        double[] target = {4, 5, 6};
        assertFalse(regression.fit(target), "3 rows for 3 coefficients: Commons Math refuses as well");
        assertArrayEquals(new double[] {4, 5, 6}, target, 0.0);
        IllegalStateException e = assertThrows(IllegalStateException.class, () -> regression.estimates(target));
        assertTrue(e.getMessage().contains("needs more than 3 rows, got 3"), e.getMessage());
        regression.addRow(new double[] {2, 3}, 0, 1);
        assertTrue(regression.fit(target));
    }

    @Test
    void fit_targetOfTheWrongLength_isRefused() {
        WeightedMillerRegression regression = new WeightedMillerRegression(2);
        assertMessage(() -> regression.fit(new double[2]), "coefficients must hold 3 values, got 2");
        assertMessage(() -> regression.estimates(new double[4]), "coefficients must hold 3 values, got 4");
    }

    @Test
    void fit_thatOverflows_isRefused() {
        WeightedMillerRegression regression = new WeightedMillerRegression(1);
        for (int k = 0; k < 5; k++) {
            regression.addRow(new double[] {1e300 * (k + 1)}, 0, 1e300, 1e10);
        }
        double[] target = {1, 2};
        assertFalse(regression.fit(target));
        assertArrayEquals(new double[] {1, 2}, target, 0.0);
    }

    private static void assertMessage(Runnable call, String expected) {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, call::run);
        assertTrue(e.getMessage().contains(expected), e.getMessage());
    }
}
