package io.github.cnl.reach;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.tasks.arm.PlanarArm;
import org.junit.jupiter.api.Test;

class JacobianProvidersTest {

    @Test
    void exact_isTheArmsJacobian_withNoUncertainty() {
        PlanarArm arm = PlanarArm.equalSegments(4);
        double[] p = {0.3, -0.2, 1.1, 0.4};
        LocalJacobian j = new ExactJacobian(arm).at(p);
        assertEquals(0, j.support());
        assertArrayEquals(arm.jacobian(p)[1], j.matrix()[1]);
    }

    @Test
    void samples_recoverALinearWorld_fromEnoughNeighbours() {
        double[][] a = {{2, -1, 0.5}, {0, 3, 1}};
        SampleStore store = new SampleStore(3, 2);
        SeededRandom rng = new SeededRandom(41);
        for (int i = 0; i < 200; i++) {
            double[] t = {0.2 * rng.nextGaussian(), 0.2 * rng.nextGaussian(), 0.2 * rng.nextGaussian()};
            store.learn(t, new double[] {5 + dot(a[0], t), -2 + dot(a[1], t)});
        }
        SampleJacobian provider = new SampleJacobian(store, new FitSettings(12, 0.5, 1e-12));
        LocalJacobian j = provider.at(new double[] {0.05, 0, -0.1});
        assertArrayEquals(a[0], j.matrix()[0], 1e-8);
        assertArrayEquals(a[1], j.matrix()[1], 1e-8);
        assertTrue(j.support() > 0 && j.support() < 0.6, "support " + j.support());
    }

    @Test
    void samples_poolAcrossTheSeamAtPi() {
        // x depends on θ1 only through a 2π-periodic function; data on both sides of ±π.
        SampleStore store = new SampleStore(1, 2);
        for (int i = -10; i <= 10; i++) {
            double t = Math.PI + 0.01 * i;
            store.learn(new double[] {t < Math.PI ? t : t - 2 * Math.PI}, new double[] {50 * Math.cos(t), 50 * Math.sin(t)});
        }
        LocalJacobian j = new SampleJacobian(store, new FitSettings(9, 0.5, 1e-12)).at(new double[] {Math.PI});
        assertEquals(0, j.get(0, 0), 1e-3);
        assertEquals(-50, j.get(1, 0), 1e-2);
        assertEquals(0.04, j.support(), 1e-9);
    }

    @Test
    void contexts_ofOneSituationEach_giveTheFitOverTheSituations() {
        int n = 6;
        PlanarArm arm = PlanarArm.equalSegments(n);
        ForwardModel model = new ForwardModel(n, 2, ForwardModel.Settings.defaults(42));
        double[][] postures = Arms.postures(n, 400, 43);
        for (double[] p : postures) {
            model.learn(p, arm.position(p));
        }
        // The store holds the situations whose context is alive (a few early ones were destroyed as useless).
        SampleStore store = new SampleStore(n, 2);
        ContextCloud cloud = model.contexts();
        for (int k = 0; k < cloud.size(); k++) {
            for (double[] p : postures) {
                if (Vectors.distance(JointSpace.wrapped(p), cloud.centre(k)) < 1e-12) {
                    store.learn(p, arm.position(p));
                }
            }
        }
        assertEquals(cloud.size(), store.size());
        ContextJacobian contexts = new ContextJacobian(model, FitSettings.DEFAULT, ContextJacobian.Pooling.CENTRES);
        SampleJacobian samples = new SampleJacobian(store, FitSettings.DEFAULT);
        for (int i = 0; i < 20; i++) {
            double[] p = store.posture(i * 17);
            LocalJacobian c = contexts.at(p);
            LocalJacobian s = samples.at(p);
            assertArrayEquals(s.matrix()[0], c.matrix()[0], 1e-6);
            assertArrayEquals(s.matrix()[1], c.matrix()[1], 1e-6);
            assertEquals(s.support(), c.support(), 1e-9);
        }
    }

    @Test
    void contexts_withSlopes_usePoolingAsAsked() {
        int n = 2;
        PlanarArm arm = PlanarArm.equalSegments(n);
        ForwardModel model = new ForwardModel(n, 2, ForwardModel.Settings.defaults(44));
        Arms.train(model, arm, 500, 45);
        assertTrue(model.contexts().slopedCount() > 0);
        ContextJacobian centres = new ContextJacobian(model, FitSettings.DEFAULT, ContextJacobian.Pooling.CENTRES);
        ContextJacobian slopes = new ContextJacobian(model, FitSettings.DEFAULT, ContextJacobian.Pooling.SLOPES);
        ContextJacobian both = new ContextJacobian(model, FitSettings.DEFAULT, ContextJacobian.Pooling.CENTRES_AND_SLOPES);
        double relative = 0;
        double[][] probes = Arms.postures(n, 20, 46);
        for (double[] p : probes) {
            double[][] c = centres.at(p).matrix();
            double[][] s = slopes.at(p).matrix();
            double[][] b = both.at(p).matrix();
            double[][] exact = arm.jacobian(p);
            relative += frobenius(c, exact) / frobenius(exact, new double[2][n]) / probes.length;
            assertTrue(frobenius(s, c) > 1e-9, "the models' slopes differ from the fit");
            assertTrue(frobenius(b, c) > 1e-9, "the slopes' prior moves the fit");
        }
        assertTrue(relative < 0.3, "mean relative error of the centres' fit " + relative);
    }

    private static double frobenius(double[][] a, double[][] b) {
        double s = 0;
        for (int i = 0; i < a.length; i++) {
            double e = Vectors.distance(a[i], b[i]);
            s += e * e;
        }
        return Math.sqrt(s);
    }

    @Test
    void tooLittleData_isAStateError() {
        SampleStore store = new SampleStore(2, 2);
        store.learn(new double[] {0, 0}, new double[] {1, 1});
        assertThrows(IllegalStateException.class, () -> new SampleJacobian(store, FitSettings.DEFAULT).at(new double[] {0, 0}));
        ForwardModel model = new ForwardModel(2, 2, ForwardModel.Settings.defaults(0));
        assertThrows(IllegalStateException.class,
                () -> new ContextJacobian(model, FitSettings.DEFAULT, ContextJacobian.Pooling.CENTRES).at(new double[] {0, 0}));
        assertThrows(IllegalArgumentException.class, () -> new ExactJacobian(PlanarArm.equalSegments(2)).at(new double[] {0}));
    }

    private static double dot(double[] a, double[] b) {
        double s = 0;
        for (int i = 0; i < a.length; i++) {
            s += a[i] * b[i];
        }
        return s;
    }
}
