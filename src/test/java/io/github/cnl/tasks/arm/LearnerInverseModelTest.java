package io.github.cnl.tasks.arm;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.SeededRandom;
import org.junit.jupiter.api.Test;

class LearnerInverseModelTest {

    private static ExperienceParameters experience(int joints, double kN, long seed) {
        return ExperienceParameters.builder().joints(joints).neighborhoodMultiplier(kN).trainingCycles(200)
                .exploitationCycles(30).seed(seed).build();
    }

    @Test
    void trainedOnTheExperiencesPostures_isTheLearnerOfLearningExperience() {
        ExperienceParameters p = experience(3, 8, 5);
        ExperienceRun run = LearningExperience.runDetailed(p);
        PlanarArm arm = run.arm();
        LearnerInverseModel model = new LearnerInverseModel("learner", arm, LearnerInverseModel.Parameters.of(p));
        assertEquals(LearningExperience.learnerConfig(p), model.config());

        TrainingSet data = TrainingSet.forExperience(arm, p.trainingCycles(), p.seed());
        assertEquals(run.trainingEndPoints(), data.endPoints());
        model.train(data);
        assertEquals(run.learner().snapshot(), model.snapshot());
        for (int i = 0; i < run.goals().size(); i++) {
            assertArrayEquals(run.reachedPostures().get(i), model.solve(run.goals().get(i)), "goal " + i);
        }
    }

    @Test
    void parametersOf_deriveTheLearnerSeedFromStreamThree() {
        ExperienceParameters p = experience(3, 2, 123);
        LearnerInverseModel.Parameters q = LearnerInverseModel.Parameters.of(p);
        assertEquals(SeededRandom.derive(123, 3), q.seed());
        assertEquals(LearnerInverseModel.learnerSeed(123), q.seed());
        assertEquals(p.precisionRange(), q.precisionRange());
        assertEquals(2, q.neighborhoodMultiplier());
        assertEquals(p.errorMargin(), q.errorMargin());
        assertEquals(p.endogenousWeight(), q.endogenousWeight());
        assertEquals(6.0, q.withNeighborhoodMultiplier(6).neighborhoodMultiplier());
        assertEquals(7L, q.withSeed(7).seed());
    }

    @Test
    void solve_answersOneAnglePerJoint() {
        PlanarArm arm = PlanarArm.equalSegments(4, 50);
        LearnerInverseModel model = new LearnerInverseModel("learner", arm,
                new LearnerInverseModel.Parameters(0.03, 0, 1, 0.1, 1));
        model.train(TrainingSet.forExperience(arm, 100, 2));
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
                () -> model.train(TrainingSet.forExperience(PlanarArm.equalSegments(2, 50), 10, 1))).getMessage());
        assertThrows(IllegalArgumentException.class, () -> new LearnerInverseModel(" ", arm, q));
        assertThrows(IllegalArgumentException.class,
                () -> new LearnerInverseModel("learner", PlanarArm.equalSegments(1, 50), q));
        assertEquals("precisionRange must be in (0, 1], got 0.0", assertThrows(IllegalArgumentException.class,
                () -> new LearnerInverseModel.Parameters(0, 0, 1, 0.1, 1)).getMessage());
        assertThrows(IllegalArgumentException.class, () -> q.withNeighborhoodMultiplier(-1));
    }
}
