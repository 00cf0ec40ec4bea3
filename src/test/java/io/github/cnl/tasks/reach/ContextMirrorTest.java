package io.github.cnl.tasks.reach;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import io.github.cnl.core.ContextLearner;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.tasks.arm.AngleUnit;
import io.github.cnl.tasks.arm.Angles;
import io.github.cnl.tasks.arm.PlanarArm;
import org.junit.jupiter.api.Test;

/** The view kept up to date from the learner's events is the view a fresh snapshot gives, cycle after cycle. */
class ContextMirrorTest {

    @Test
    void followsTheLearner_withAndWithoutCooperation_inEveryRegime() {
        for (int n : new int[] {2, 6}) {
            for (double kN : new double[] {0, 8}) {
                PlanarArm arm = PlanarArm.equalSegments(n);
                ContextLearner learner = new ContextLearner(LearnerConfig.builder().perceptions(n)
                        .neighborhoodMultiplier(kN).seed(81).build());
                ContextMirror live = new ContextMirror(learner, AngleUnit.CENTIRADIAN);
                double[][] postures = Arms.postures(n, 240, 82 + n);
                for (int i = 0; i < postures.length; i++) {
                    double[] p = new double[n];
                    for (int j = 0; j < n; j++) {
                        p[j] = AngleUnit.CENTIRADIAN.toUnit(Angles.wrap(postures[i][j]));
                    }
                    learner.learn(p, arm.position(postures[i])[0]);
                    if (i % 7 == 3 || i == postures.length - 1) {
                        live.refresh();
                        ContextMirror fresh = new ContextMirror(learner, AngleUnit.CENTIRADIAN);
                        fresh.refresh();
                        assertSame(fresh.copy(), live.copy(), n + " joints, k_N " + kN + ", cycle " + i);
                    }
                }
            }
        }
    }

    private static void assertSame(ContextCloud expected, ContextCloud actual, String where) {
        assertEquals(expected.size(), actual.size(), where);
        assertEquals(expected.slopedCount(), actual.slopedCount(), where);
        for (int k = 0; k < expected.size(); k++) {
            assertArrayEquals(expected.centre(k), actual.centre(k), 0, where);
            assertEquals(expected.value(k), actual.value(k), 0, where);
            assertArrayEquals(expected.slopes(k), actual.slopes(k), 0, where);
        }
    }
}
