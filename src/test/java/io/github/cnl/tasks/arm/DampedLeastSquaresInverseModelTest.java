package io.github.cnl.tasks.arm;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.tasks.Episode;
import java.util.List;
import org.junit.jupiter.api.Test;

class DampedLeastSquaresInverseModelTest {

    @Test
    void solve_twoJoints_reachesTheClosedFormSolution() {
        // Two segments of 25: a goal at distance r needs cos θ2 = (r² − 2·25²) / (2·25²).
        PlanarArm arm = PlanarArm.equalSegments(2, 50);
        double tolerance = 1e-9 * arm.reachableZone().diameter();
        DampedLeastSquaresInverseModel dls = new DampedLeastSquaresInverseModel(arm);
        dls.train(TrainingSet.forEpisode(arm, 100, 3));
        for (Point2 goal : List.of(new Point2(30, 10), new Point2(-5, 42), new Point2(0.5, -0.25),
                new Point2(-35, -20))) {
            double[] angles = dls.solve(goal);
            Point2 reached = arm.endEffector(angles);
            assertTrue(goal.distance(reached) <= tolerance, goal + " reached " + reached);
            double r2 = goal.x() * goal.x() + goal.y() * goal.y();
            assertEquals((r2 - 2 * 625) / (2 * 625), Math.cos(angles[1]), 1e-7, "cos θ2 for " + goal);
        }
    }

    @Test
    void refine_knownPosture_convergesFromAFarStart() {
        PlanarArm arm = PlanarArm.equalSegments(2, 50);
        double[] target = {0.3, 1.1};
        Point2 goal = arm.endEffector(target);
        DampedLeastSquaresInverseModel.Solution s =
                new DampedLeastSquaresInverseModel(arm).refine(new double[] {-2.0, -0.5}, goal);
        assertTrue(s.distance() <= 1e-9 * 100, "distance " + s.distance());
        assertTrue(s.iterations() <= DampedLeastSquaresInverseModel.DEFAULT_MAX_ITERATIONS);
        assertEquals(goal.distance(arm.endEffector(s.angles())), s.distance(), 1e-12);
    }

    @Test
    void solve_threeJoints_errorIsPracticallyZeroOnEveryGoal() {
        PlanarArm arm = PlanarArm.equalSegments(3, 50);
        DampedLeastSquaresInverseModel dls = new DampedLeastSquaresInverseModel(arm);
        dls.train(TrainingSet.forEpisode(arm, 1000, 21));
        SeededRandom goals = new SeededRandom(SeededRandom.derive(21, Episode.GOAL_STREAM));
        for (int i = 0; i < 200; i++) {
            Point2 goal = arm.reachableZone().sample(GoalSampling.AREA, goals);
            double e = GoalError.normalized(goal, arm.endEffector(dls.solve(goal)), arm.reachableZone());
            assertTrue(e <= 1e-9, goal + ": E_T = " + e);
        }
    }

    @Test
    void refine_unreachableGoal_neverPassesTheStretchedArmAndOnlyAcceptsImprovements() {
        // (60, 0) is 10 beyond the stretched arm: no posture comes nearer than 10. Near the
        // stretched posture the Jacobian is singular along the arm, so the search slows down there.
        PlanarArm arm = PlanarArm.equalSegments(3, 50);
        double[] start = {0.4, 0.3, -0.2};
        Point2 goal = new Point2(60, 0);
        double startDistance = goal.distance(arm.endEffector(start));
        DampedLeastSquaresInverseModel.Solution s = new DampedLeastSquaresInverseModel(arm).refine(start, goal);
        assertTrue(s.distance() >= 10 - 1e-12, "distance " + s.distance());
        assertTrue(s.distance() < 10.1 && s.distance() < startDistance,
                "distance " + s.distance() + " from " + startDistance);
        assertEquals(DampedLeastSquaresInverseModel.DEFAULT_MAX_ITERATIONS, s.iterations());
    }

    @Test
    void refine_zeroIterations_returnsTheStart() {
        PlanarArm arm = PlanarArm.equalSegments(2, 50);
        double[] start = {0.2, 0.4};
        DampedLeastSquaresInverseModel.Solution s =
                new DampedLeastSquaresInverseModel(arm, 0, 1e-9).refine(start, new Point2(10, 10));
        assertArrayEquals(start, s.angles());
        assertEquals(0, s.iterations());
    }

    @Test
    void badInput_throwsNamingTheArgument() {
        PlanarArm arm = PlanarArm.equalSegments(3, 50);
        assertEquals("maxIterations must be >= 0, got -1", assertThrows(IllegalArgumentException.class,
                () -> new DampedLeastSquaresInverseModel(arm, -1, 1e-9)).getMessage());
        assertEquals("tolerance must be finite and >= 0, got NaN", assertThrows(IllegalArgumentException.class,
                () -> new DampedLeastSquaresInverseModel(arm, 10, Double.NaN)).getMessage());
        DampedLeastSquaresInverseModel dls = new DampedLeastSquaresInverseModel(arm);
        assertEquals("data must have 3 joints, got 2", assertThrows(IllegalArgumentException.class,
                () -> dls.train(TrainingSet.forEpisode(PlanarArm.equalSegments(2, 50), 10, 1))).getMessage());
        assertEquals("initial must have 3 angles, got 2", assertThrows(IllegalArgumentException.class,
                () -> dls.refine(new double[2], Point2.ORIGIN)).getMessage());
        assertThrows(IllegalArgumentException.class,
                () -> dls.refine(new double[] {0, Double.NaN, 0}, Point2.ORIGIN));
        assertThrows(IllegalStateException.class, () -> dls.solve(Point2.ORIGIN));
    }
}
