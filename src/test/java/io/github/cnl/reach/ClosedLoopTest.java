package io.github.cnl.reach;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.tasks.arm.LearnerInverseModel;
import io.github.cnl.tasks.arm.PlanarArm;
import java.util.List;
import org.junit.jupiter.api.Test;

class ClosedLoopTest {

    /**
     * The loop apart from learning: with the arm's exact Jacobian, the damped steps reach every goal
     * to 0.01 % of the reach diameter, at every number of joints. Goals are uniform over the disk of
     * 98 % of the reach: in the outer rim the stretched arm is singular and the damped steps creep
     * (measured on other seeds: about 1.5 % of all area-uniform goals there need more than 30 executions).
     */
    @Test
    void withTheExactJacobian_theDampedLoopReachesEveryGoal_atEveryNumberOfJoints() {
        ReachSettings settings = ReachSettings.builder().attempts(30).tolerance(1e-4).build();
        for (int n = 2; n <= 30; n++) {
            PlanarArm arm = PlanarArm.equalSegments(n);
            SampleStore store = new SampleStore(n, 2);
            for (double[] p : Arms.postures(n, 200, SeededRandom.derive(61, n))) {
                store.learn(p, arm.position(p));
            }
            ClosedLoop loop = new ClosedLoop(new JacobianExploitation(store, new ExactJacobian(arm), settings),
                    arm::position, ReachableShell.of(arm), List.of());
            for (double[] goal : Arms.goals(arm, 10, 0.98, SeededRandom.derive(62, n))) {
                ReachResult r = loop.reach(goal);
                assertTrue(r.finalError() <= 1e-4, n + " joints, goal " + java.util.Arrays.toString(goal) + ": " + r);
                assertTrue(r.executions() <= 30);
                assertEquals(r.finalError(), r.landings()[r.executions() - 1], "it stops at the landing that is within");
                assertArrayEquals(arm.position(r.posture()), r.position(), 1e-12);
            }
        }
    }

    @Test
    void everyExecution_isLearntByBothLearners_andStored() {
        PlanarArm arm = PlanarArm.equalSegments(4);
        Reacher reacher = Reacher.builder(4, 2).forwardModel(ForwardModel.Settings.defaults(63))
                .inverseLearner(new LearnerInverseModel.Parameters(0.03, 4, 1, 0.1, 64))
                .reach(ReachSettings.builder().attempts(3).tolerance(2e-3).build()).build();
        Arms.train(reacher, arm, 300, 65);
        ForwardModel forward = reacher.forwardModel().orElseThrow();
        InverseLearner inverse = reacher.inverseLearner().orElseThrow();
        assertEquals(300, forward.learningCycles());
        assertEquals(300, inverse.statistics().learningCycles());
        ClosedLoop loop = reacher.closedLoop(arm::position, ReachableShell.of(arm));
        int executions = 0;
        boolean stoppedEarly = false;
        for (double[] goal : Arms.goals(arm, 12, 1, 66)) {
            ReachResult r = loop.reach(goal);
            executions += r.executions();
            stoppedEarly |= r.executions() < 3;
            assertEquals(300 + executions, forward.learningCycles());
            assertEquals(300 + executions, forward.statistics().learningCycles());
            assertEquals(300 + executions, inverse.statistics().learningCycles());
            assertEquals(300 + executions, reacher.store().size());
            assertArrayEquals(r.posture(), reacher.store().posture(300 + executions - r.executions()
                    + indexOfBest(r)), 0);
        }
        assertTrue(stoppedEarly, "some goal was reached within the tolerance before the last attempt");
        assertTrue(executions > 12);
    }

    @Test
    void aGoalOutsideTheReachableZone_isAnsweredForTheNearestReachablePoint_andSaysSo() {
        PlanarArm arm = PlanarArm.equalSegments(3);
        Reacher reacher = Reacher.builder(3, 2).reach(ReachSettings.builder().attempts(2).build()).build();
        Arms.train(reacher, arm, 300, 67);
        ClosedLoop loop = reacher.closedLoop(arm::position, ReachableShell.of(arm));
        ReachResult r = loop.reach(new double[] {0, -80});
        assertTrue(r.projected());
        assertArrayEquals(new double[] {0, -80}, r.requested());
        assertArrayEquals(new double[] {0, -50}, r.goal(), 1e-12);
        assertEquals(Vectors.distance(r.goal(), r.position()) / 100, r.finalError(), 1e-15);
        ReachResult inside = loop.reach(new double[] {10, 10});
        assertFalse(inside.projected());
        assertArrayEquals(inside.requested(), inside.goal());
    }

    @Test
    void aMalformedGoal_isRefusedBeforeAnyExecution() {
        PlanarArm arm = PlanarArm.equalSegments(3);
        Reacher reacher = Reacher.builder(3, 2).reach(ReachSettings.builder().attempts(3).build()).build();
        Arms.train(reacher, arm, 100, 68);
        int[] executed = {0};
        ClosedLoop loop = reacher.closedLoop(p -> {
            executed[0]++;
            return arm.position(p);
        }, ReachableShell.of(arm));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> loop.reach(new double[] {1, Double.NaN}));
        assertEquals("goal[1] must be finite, got NaN", e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> loop.reach(new double[] {1, 2, 3}));
        assertEquals(0, executed[0]);
        assertEquals(100, reacher.store().size());
        assertEquals(100, reacher.forwardModel().orElseThrow().learningCycles());
    }

    @Test
    void theStoreItself_isNotALearnerToAdd() {
        SampleStore store = new SampleStore(2, 2);
        JacobianExploitation open = new JacobianExploitation(store, new SampleJacobian(store, FitSettings.DEFAULT),
                ReachSettings.builder().build());
        PlanarArm arm = PlanarArm.equalSegments(2);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> new ClosedLoop(open, arm::position, ReachableShell.of(arm), List.of(store)));
        assertTrue(e.getMessage().contains("sample store"), e.getMessage());
        assertThrows(IllegalArgumentException.class,
                () -> new ClosedLoop(open, arm::position, new ReachableShell(3, 0, 50), List.of()));
        assertThrows(IllegalStateException.class,
                () -> new ClosedLoop(open, arm::position, ReachableShell.of(arm), List.of()).reach(new double[] {1, 1}));
    }

    private static int indexOfBest(ReachResult r) {
        double[] l = r.landings();
        int best = 0;
        for (int i = 1; i < l.length; i++) {
            if (l[i] < l[best]) {
                best = i;
            }
        }
        return best;
    }
}
