package io.github.cnl.reach;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.tasks.arm.LearnerInverseModel;
import io.github.cnl.tasks.arm.SpatialArm;
import java.util.List;
import org.junit.jupiter.api.Test;

/**
 * The reaching methods on the 3-D arm ({@link SpatialArm}): 3 × n Jacobians, goals in its reachable
 * volume, the same damped loop as in the plane. The seeds are none the parameters were chosen on.
 */
class SpatialReachingTest {

    private static final double ARM_LENGTH = 50;

    /**
     * The loop apart from learning: with the arm's exact Jacobian, the damped steps reach every goal
     * to 0.01 % of the reach diameter. Goals are at least 2 % of the arm's length inside the border
     * of the volume, where the stretched arm is singular and the steps creep.
     */
    @Test
    void withTheExactJacobian_theDampedLoopReachesEveryGoal_atSeveralNumbersOfJoints() {
        ReachSettings settings = ReachSettings.builder().attempts(30).tolerance(1e-4).build();
        for (int n : new int[] {3, 4, 6, 10, 20, 30}) {
            SpatialArm arm = new SpatialArm(n, ARM_LENGTH);
            SampleStore store = new SampleStore(n, 3);
            Arms.train(store, arm, 200, SeededRandom.derive(261, n));
            ClosedLoop loop = new ClosedLoop(new JacobianExploitation(store, new ExactJacobian(arm), settings),
                    arm::position, ReachableSet.of(arm), List.of());
            for (double[] goal : Arms.goals(arm, 10, 0.02, SeededRandom.derive(262, n))) {
                ReachResult r = loop.reach(goal);
                assertFalse(r.projected());
                assertTrue(r.finalError() <= 1e-4, n + " joints, goal " + java.util.Arrays.toString(goal) + ": " + r);
                assertArrayEquals(arm.position(r.posture()), r.position(), 1e-12);
            }
        }
    }

    @Test
    void everyExecution_isLearntByBothLearners_andStored() {
        SpatialArm arm = new SpatialArm(5, ARM_LENGTH);
        Reacher reacher = Reacher.builder(5, 3).forwardModel(ForwardModel.Settings.defaults(263))
                .inverseLearner(new LearnerInverseModel.Parameters(0.03, 4, 1, 0.1, 264))
                .reach(ReachSettings.builder().attempts(3).build()).build();
        Arms.train(reacher, arm, 300, 265);
        ForwardModel forward = reacher.forwardModel().orElseThrow();
        InverseLearner inverse = reacher.inverseLearner().orElseThrow();
        assertEquals(3, forward.config().outputs());
        assertEquals(3 + 5 - 1, inverse.config().perceptions());
        ClosedLoop loop = reacher.closedLoop(arm::position, ReachableSet.of(arm));
        int executions = 0;
        for (double[] goal : Arms.goals(arm, 12, 0, 266)) {
            ReachResult r = loop.reach(goal);
            assertEquals(3, r.executions());
            executions += r.executions();
            assertEquals(300 + executions, forward.learningCycles());
            assertEquals(300 + executions, inverse.statistics().learningCycles());
            assertEquals(300 + executions, reacher.store().size());
        }
    }

    @Test
    void theClosedLoopsMeanError_fallsWithEachAttempt() {
        for (int n : new int[] {3, 6}) {
            SpatialArm arm = new SpatialArm(n, ARM_LENGTH);
            PairedDifferences first = new PairedDifferences();
            PairedDifferences second = new PairedDifferences();
            for (int e = 0; e < 2; e++) {
                long seed = SeededRandom.derive(8201, n, e);
                Reacher reacher = Reacher.builder(n, 3).forwardModel(ForwardModel.Settings.defaults(seed))
                        .reach(ReachSettings.builder().attempts(3).build()).build();
                Arms.train(reacher, arm, 1000, seed);
                ClosedLoop loop = reacher.closedLoop(arm::position, ReachableSet.of(arm));
                for (double[] g : Arms.goals(arm, 50, 0, SeededRandom.derive(seed, 2))) {
                    ReachResult r = loop.reach(g);
                    first.add(r.errorAfter(1) - r.errorAfter(2));
                    second.add(r.errorAfter(2) - r.errorAfter(3));
                }
            }
            assertTrue(first.mean() > 4 * first.standardError(), n + " joints, attempt 1 to 2: " + first);
            assertTrue(second.mean() > 4 * second.standardError(), n + " joints, attempt 2 to 3: " + second);
        }
    }

    @Test
    void aGoalOutsideTheVolume_isAnsweredForTheNearestReachablePoint_andSaysSo() {
        SpatialArm arm = new SpatialArm(4, ARM_LENGTH);
        Reacher reacher = Reacher.builder(4, 3).reach(ReachSettings.builder().attempts(2).build()).build();
        Arms.train(reacher, arm, 300, 267);
        ClosedLoop loop = reacher.closedLoop(arm::position, ReachableSet.of(arm));
        ReachResult r = loop.reach(new double[] {0, 0, 80});
        assertTrue(r.projected());
        assertArrayEquals(new double[] {0, 0, 80}, r.requested());
        // On the axis every point of the circle C (radius l) is as near: the answer is R from (l, 0, 0).
        double l = ARM_LENGTH / 4;
        double d = Math.hypot(l, 80);
        assertArrayEquals(new double[] {l - 3 * l * l / d, 0, 3 * l * 80 / d}, r.goal(), 1e-9);
        assertEquals(Vectors.distance(r.goal(), r.position()) / 100, r.finalError(), 1e-15);
    }
}
