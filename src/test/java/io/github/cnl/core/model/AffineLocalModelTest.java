package io.github.cnl.core.model;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.SeededRandom;
import org.junit.jupiter.api.Test;

class AffineLocalModelTest {

    private static final double[] START = {-1, 2};
    private static final double[] END = {1, 6};
    private static final double[][] XS = {{0.2, 3}, {-0.5, 5.5}, {0.9, 2.5}};

    /**
     * Each output of an update is the update of that output alone from the same generator state: the
     * artificial perceptions are drawn once and labelled by each output's own function.
     */
    @Test
    void update_eachOutput_isTheSingleOutputUpdateOfTheSameDraws() {
        double[][] coefficients = {{0.5, 2, -1}, {-3, 0, 4}, {1, 1, 1}};
        double[][] ys = {{4, 1, 0}, {-2, 7, 1}, {1.5, 2, 3}};
        AffineLocalModel model = AffineLocalModel.of(coefficients);
        SeededRandom random = new SeededRandom(17);
        long[] before = random.state();
        assertEquals(0, ReferenceUpdate.update(model, XS, ys, 3, 0.25, START, END, random));
        for (int k = 0; k < coefficients.length; k++) {
            MillerLocalModel alone = new MillerLocalModel(coefficients[k]);
            SeededRandom replay = SeededRandom.fromState(before);
            double[] column = {ys[0][k], ys[1][k], ys[2][k]};
            assertTrue(ReferenceUpdate.update(alone, XS, column, 3, 0.25, START, END, replay));
            assertArrayEquals(alone.coefficients(), model.coefficients(k), 0.0, "output " + k);
            assertArrayEquals(random.state(), replay.state(), "the draws are those of one output");
        }
    }

    @Test
    void oneOutput_asALocalModel_isTheMillerModelBitForBit() {
        double[][] ys = {{4}, {-2}, {1.5}};
        LocalModel one = LocalModel.of(new double[][] {{0.5, 2, -1}});
        assertInstanceOf(MillerLocalModel.class, one);
        AffineLocalModel wrapped = AffineLocalModel.of(new double[][] {{0.5, 2, -1}});
        assertEquals(0, ReferenceUpdate.update(one, XS, ys, 3, 0.1, START, END, new SeededRandom(5)));
        assertEquals(0, ReferenceUpdate.update(wrapped, XS, ys, 3, 0.1, START, END, new SeededRandom(5)));
        assertArrayEquals(one.coefficients(0), wrapped.coefficients(0), 0.0);
    }

    @Test
    void update_oneOutputFailing_keepsItsFunctionAndUpdatesTheOthers() {
        AffineLocalModel model = AffineLocalModel.of(new double[][] {{1, 2, 3}, {0, 0, 0}});
        double[][] xs = {{0.5, 4}};
        int failed = ReferenceUpdate.update(model, xs, new double[][] {{1e308, 1}}, 1, 0.5, START, END, new SeededRandom(1));
        assertEquals(1, failed);
        assertArrayEquals(new double[] {1, 2, 3}, model.coefficients(0));
        assertTrue(Math.abs(model.predict(1, xs[0]) - 0.5) < 0.5, "output 1 moved towards its situation");
    }

    @Test
    void constantAndCopy_areIndependentModels() {
        AffineLocalModel model = AffineLocalModel.constant(2, new double[] {3, -1});
        assertEquals(2, model.outputs());
        assertEquals(2, model.dimension());
        double[] out = new double[2];
        model.predictAll(new double[] {7, 8}, out);
        assertArrayEquals(new double[] {3, -1}, out);
        AffineLocalModel copy = model.copy();
        ReferenceUpdate.update(copy, XS, new double[][] {{5, 5}, {5, 5}, {5, 5}}, 3, 0.5, START, END, new SeededRandom(2));
        assertEquals(3, model.predict(0, new double[] {0, 0}));
        assertEquals(1, model.slopeNorm(1));
    }

    @Test
    void of_malformedCoefficients_isRefused() {
        assertThrows(IllegalArgumentException.class, () -> AffineLocalModel.of(new double[0][]));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> AffineLocalModel.of(new double[][] {{1, 2}, {1, 2, 3}}));
        assertEquals("output 1 has 3 coefficients, output 0 has 2", e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> new MillerLocalModel(new double[] {1, 2}).predict(1,
                new double[] {0}));
    }
}
