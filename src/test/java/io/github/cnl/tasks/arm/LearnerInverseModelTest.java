package io.github.cnl.tasks.arm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.SeededRandom;
import org.junit.jupiter.api.Test;

class LearnerInverseModelTest {

    @Test
    void learnerSeed_derivesFromTheLearnerStreamOfTheEpisode() {
        LearnerInverseModel.Parameters q = new LearnerInverseModel.Parameters(0.03, 2, 1, 0.1,
                LearnerInverseModel.learnerSeed(123));
        assertEquals(SeededRandom.derive(123, 3), q.seed());
        assertEquals(6.0, q.withNeighborhoodMultiplier(6).neighborhoodMultiplier());
        assertEquals(7L, q.withSeed(7).seed());
        assertEquals(0.03, q.withSeed(7).precisionRange());
    }

    @Test
    void solve_answersOneAnglePerJoint() {
        PlanarArm arm = PlanarArm.equalSegments(4, 50);
        LearnerInverseModel model = new LearnerInverseModel("learner", arm,
                new LearnerInverseModel.Parameters(0.03, 0, 1, 0.1, 1));
        model.train(TrainingSet.forEpisode(arm, 100, 2));
        double[] angles = model.solve(new Point2(10, -20));
        assertEquals(4, angles.length);
        assertTrue(arm.reachableZone().contains(arm.endEffector(angles)));
    }

    @Test
    void misuse_throws() {
        PlanarArm arm = PlanarArm.equalSegments(3, 50);
        LearnerInverseModel.Parameters q = new LearnerInverseModel.Parameters(0.03, 0, 1, 0.1, 1);
        LearnerInverseModel model = new LearnerInverseModel("learner", arm, q);
        assertEquals("learner must be trained before it solves",
                assertThrows(IllegalStateException.class, () -> model.solve(Point2.ORIGIN)).getMessage());
        assertEquals("data must have 3 joints, got 2", assertThrows(IllegalArgumentException.class,
                () -> model.train(TrainingSet.forEpisode(PlanarArm.equalSegments(2, 50), 10, 1))).getMessage());
        assertThrows(IllegalArgumentException.class, () -> new LearnerInverseModel(" ", arm, q));
        assertThrows(IllegalArgumentException.class,
                () -> new LearnerInverseModel("learner", PlanarArm.equalSegments(1, 50), q));
        assertEquals("precisionRange must be in (0, 1], got 0.0", assertThrows(IllegalArgumentException.class,
                () -> new LearnerInverseModel.Parameters(0, 0, 1, 0.1, 1)).getMessage());
        assertThrows(IllegalArgumentException.class, () -> q.withNeighborhoodMultiplier(-1));
    }
}
