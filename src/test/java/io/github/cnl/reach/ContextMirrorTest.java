package io.github.cnl.reach;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.tasks.arm.PlanarArm;
import org.junit.jupiter.api.Test;

/**
 * The view of the contexts kept up to date from the learner's events gives exactly the Jacobians a
 * fresh snapshot gives, cycle after cycle, near the contexts that just changed and far from them.
 */
class ContextMirrorTest {

    @Test
    void followsTheLearner_withAndWithoutCooperation_inEveryRegime() {
        for (int n : new int[] {2, 6}) {
            for (double kN : new double[] {0, 8}) {
                PlanarArm arm = PlanarArm.equalSegments(n);
                ForwardModel.Settings settings = ForwardModel.Settings.defaults(81).withNeighborhoodMultiplier(kN);
                ForwardModel followed = new ForwardModel(n, 2, settings);
                ForwardModel fresh = new ForwardModel(n, 2, settings);
                ContextJacobian incremental = new ContextJacobian(followed, FitSettings.DEFAULT, ContextJacobian.Pooling.CENTRES);
                ContextJacobian reference = new ContextJacobian(fresh, FitSettings.DEFAULT, ContextJacobian.Pooling.CENTRES);
                double[][] postures = Arms.postures(n, 300, 82 + n);
                double[][] probes = Arms.postures(n, 300, 90 + n);
                int compared = 0;
                for (int i = 0; i < postures.length; i++) {
                    double[] x = arm.position(postures[i]);
                    followed.learn(postures[i], x);
                    fresh.learn(postures[i], x);
                    if (i >= 20 && i % 3 == 0) {
                        for (double[] q : new double[][] {postures[i], postures[i - 1], probes[i]}) {
                            fresh.contexts();
                            LocalJacobian expected = reference.at(q);
                            LocalJacobian actual = incremental.at(q);
                            assertEquals(expected, actual, n + " joints, k_N " + kN + ", cycle " + i);
                            compared++;
                        }
                    }
                }
                assertTrue(compared > 200);
                assertEquals(fresh.contexts().size(), followed.contexts().size());
                assertEquals(fresh.contexts().slopedCount(), followed.contexts().slopedCount());
            }
        }
    }
}
