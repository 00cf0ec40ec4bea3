package io.github.cnl.reach;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.tasks.arm.AngleUnit;
import io.github.cnl.tasks.arm.Angles;
import io.github.cnl.tasks.arm.PlanarArm;
import org.junit.jupiter.api.Test;

class ForwardModelTest {

    @Test
    void learn_isOneCycleOfOneLearnerOfEveryCoordinate() {
        PlanarArm arm = PlanarArm.equalSegments(3);
        ForwardModel m = new ForwardModel(3, 2, ForwardModel.Settings.defaults(4));
        Arms.train(m, arm, 50, 31);
        assertEquals(50, m.learningCycles());
        assertEquals(50, m.statistics().learningCycles());
        assertEquals(2, m.config().outputs());
        assertEquals(3, m.config().perceptions());
        assertEquals(2, m.predict(new double[] {0.1, 0.2, 0.3}).length);
        assertEquals(2, m.contexts().outputs());
    }

    @Test
    void everyAngleIsWrapped_soATurnMoreIsTheSamePosture() {
        PlanarArm arm = PlanarArm.equalSegments(3);
        ForwardModel m = new ForwardModel(3, 2, ForwardModel.Settings.defaults(4));
        Arms.train(m, arm, 200, 32);
        double[] p = {3.1, -0.4, 0.7};
        for (int j = 0; j < 3; j++) {
            double[] q = p.clone();
            q[j] += 4 * Math.PI;
            assertArrayEquals(m.predict(p), m.predict(q), 1e-9, "joint " + j);
        }
    }

    @Test
    void withoutCooperation_fromSixJoints_everyContextHoldsOneSituationAndAConstantModel() {
        PlanarArm arm = PlanarArm.equalSegments(6);
        ForwardModel m = new ForwardModel(6, 2, ForwardModel.Settings.defaults(4));
        double[][] postures = Arms.postures(6, 300, 33);
        for (double[] p : postures) {
            m.learn(p, arm.position(p));
        }
        ContextCloud c = m.contexts();
        assertEquals(0, c.slopedCount());
        assertTrue(c.size() >= 295, "one context per situation (a few destroyed as useless), got " + c.size());
        int matched = 0;
        for (int k = 0; k < c.size(); k++) {
            for (double[] p : postures) {
                if (Math.abs(Angles.wrap(p[0]) - c.centre(k)[0]) < 1e-12) {
                    assertArrayEquals(JointSpace.wrapped(p), c.centre(k), 1e-12);
                    assertEquals(arm.position(p)[0], c.value(k, 0), 1e-9);
                    assertEquals(arm.position(p)[1], c.value(k, 1), 1e-9);
                    assertArrayEquals(new double[6], c.slopes(k, 1));
                    matched++;
                }
            }
        }
        assertEquals(c.size(), matched);
    }

    @Test
    void withCooperation_theModelsGetSlopes() {
        PlanarArm arm = PlanarArm.equalSegments(6);
        ForwardModel m = new ForwardModel(6, 2, ForwardModel.Settings.defaults(4).withNeighborhoodMultiplier(8));
        Arms.train(m, arm, 300, 34);
        ContextCloud c = m.contexts();
        assertTrue(c.slopedCount() > c.size() / 2, "" + c.slopedCount());
        int k = 0;
        while (Vectors.norm(c.slopes(k, 0)) == 0) {
            k++;
        }
        assertTrue(Vectors.norm(c.slopes(k, 1)) > 0, "a sloped context has slopes on both coordinates");
    }

    @Test
    void badInput_isRefused_andNothingIsLearnt() {
        ForwardModel m = new ForwardModel(3, 2, ForwardModel.Settings.defaults(4));
        m.learn(new double[] {0, 0, 0}, new double[] {50, 0});
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> m.learn(new double[] {0, 0}, new double[] {1, 1}));
        assertTrue(e.getMessage().contains("posture must hold 3 values"), e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> m.learn(new double[] {0, 0, 0}, new double[] {1}));
        assertThrows(IllegalArgumentException.class, () -> m.learn(new double[] {0, Double.NaN, 0}, new double[] {1, 1}));
        assertEquals(1, m.learningCycles());
        assertThrows(IllegalArgumentException.class,
                () -> new ForwardModel.Settings(0, 0, 1, AngleUnit.CENTIRADIAN, 0));
        assertThrows(IllegalArgumentException.class, () -> new ForwardModel(0, 2, ForwardModel.Settings.defaults(0)));
    }
}
