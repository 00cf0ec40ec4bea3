package io.github.cnl.core.model;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.SeededRandom;
import java.util.ArrayList;
import java.util.List;
import org.apache.commons.math3.stat.regression.OLSMultipleLinearRegression;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

class MillerLocalModelTest {

    private static final double[] START = {-1, 2};
    private static final double[] END = {1, 6};

    @Test
    void artificialCount_followsTheFormulaWithItsMinimum() {
        assertEquals(9, MillerLocalModel.artificialCount(1, 0.1, 3), "1 * 0.9 / 0.1 = 9, not 10 by rounding noise");
        assertEquals(33, MillerLocalModel.artificialCount(1, 0.1, 31), "at least n + 2");
        assertEquals(90, MillerLocalModel.artificialCount(10, 0.1, 2));
        assertEquals(3, MillerLocalModel.artificialCount(3, 0.5, 1));
    }

    @Test
    void repetitions_makeTheSituationsWeighW() {
        assertEquals(1, MillerLocalModel.repetitions(9, 1, 0.1));
        assertEquals(4, MillerLocalModel.repetitions(33, 1, 0.1), "33 * 0.1 / 0.9 = 3.67");
        assertEquals(1, MillerLocalModel.repetitions(90, 10, 0.1));
    }

    @Test
    void update_equalsOrdinaryLeastSquaresOnTheSameRows() {
        MillerLocalModel model = new MillerLocalModel(new double[] {0.5, 2, -1});
        double[][] xs = {{0.2, 3}, {-0.5, 5.5}, {0.9, 2.5}};
        double[] ys = {4, -2, 1.5};
        double w = 0.25;
        SeededRandom random = new SeededRandom(17);
        SeededRandom replay = random.copy();

        assertTrue(ReferenceUpdate.update(model, xs, ys, 3, w, START, END, random));

        // The same rows, built by hand: N_a artificial situations labelled by the previous model, then
        // each situation repeated round(N_a w / (m (1 - w))) times.
        MillerLocalModel previous = new MillerLocalModel(new double[] {0.5, 2, -1});
        int na = Math.max((int) Math.ceil(3 * 0.75 / 0.25 - 1e-9), 4);
        int reps = (int) Math.max(1, Math.round(na * w / (3 * (1 - w))));
        List<double[]> rows = new ArrayList<>();
        List<Double> labels = new ArrayList<>();
        for (int k = 0; k < na; k++) {
            double[] x = new double[2];
            for (int i = 0; i < 2; i++) {
                x[i] = (START[i] + END[i]) / 2 + Math.sqrt((END[i] - START[i]) / 10) * replay.nextGaussian();
            }
            rows.add(x);
            labels.add(previous.predict(x));
        }
        for (int s = 0; s < 3; s++) {
            for (int r = 0; r < reps; r++) {
                rows.add(xs[s]);
                labels.add(ys[s]);
            }
        }
        OLSMultipleLinearRegression ols = new OLSMultipleLinearRegression();
        double[] y = labels.stream().mapToDouble(Double::doubleValue).toArray();
        ols.newSampleData(y, rows.toArray(new double[0][]));
        assertArrayEquals(ols.estimateRegressionParameters(), model.coefficients(), 1e-8);
    }

    @ParameterizedTest
    @ValueSource(doubles = {0.1, 0.3, 0.5})
    void update_situationsOfWeightW_moveTheFitAtTheCentreByAboutW(double w) {
        // f = 0 on [-1, 1]^2; ten situations labelled 1, spread like the artificial ones: on average the
        // new fit at the centre is w, the fraction of the rows they make up.
        MillerLocalModel model = MillerLocalModel.constant(2, 0);
        SeededRandom random = new SeededRandom(3);
        double sd = Math.sqrt(2.0 / 10);
        double mean = 0;
        int trials = 300;
        for (int t = 0; t < trials; t++) {
            double[][] xs = new double[10][];
            for (int k = 0; k < xs.length; k++) {
                xs[k] = new double[] {sd * random.nextGaussian(), sd * random.nextGaussian()};
            }
            double[] ys = new double[xs.length];
            java.util.Arrays.fill(ys, 1);
            MillerLocalModel m = model.copy();
            assertTrue(ReferenceUpdate.update(m, xs, ys, xs.length, w, new double[] {-1, -1}, new double[] {1, 1}, random));
            mean += m.predict(new double[] {0, 0}) / trials;
        }
        assertEquals(w, mean, 0.02);
    }

    @Test
    void update_fitThatOverflows_keepsThePreviousModelAndSaysSo() {
        MillerLocalModel model = new MillerLocalModel(new double[] {1, 2, 3});
        double[][] xs = {{1e300, 1e300}};
        boolean ok = ReferenceUpdate.update(model, xs, new double[] {1e300}, 1, 0.5, START, END, new SeededRandom(1));
        assertFalse(ok);
        assertArrayEquals(new double[] {1, 2, 3}, model.coefficients());
    }

    @Test
    void constructor_nonFiniteCoefficient_isRefused() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> new MillerLocalModel(new double[] {1, Double.NaN}));
        assertTrue(e.getMessage().contains("coefficient 1"), e.getMessage());
    }

    @Test
    void predict_isTheAffineFunction() {
        MillerLocalModel model = new MillerLocalModel(new double[] {1, 2, -3});
        assertEquals(1 + 2 * 4 - 3 * 5, model.predict(new double[] {4, 5}));
        assertEquals(Math.sqrt(1 + 4 + 9), model.slopeNorm(), 1e-15);
    }
}
