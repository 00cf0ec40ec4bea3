package io.github.cnl.studies;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.LearnerStatistics;
import io.github.cnl.core.SeededRandom;
import io.github.cnl.tasks.EpisodeOutcome;
import io.github.cnl.tasks.SampleSummary;
import io.github.cnl.tasks.arm.Exploration;
import io.github.cnl.tasks.arm.GoalError;
import io.github.cnl.tasks.arm.GoalSampling;
import io.github.cnl.tasks.arm.LearnerInverseModel;
import io.github.cnl.tasks.arm.PlanarArm;
import io.github.cnl.tasks.arm.Point2;
import io.github.cnl.tasks.arm.ReachableZone;
import io.github.cnl.tasks.arm.TrainingSet;
import java.util.List;
import org.junit.jupiter.api.Test;

class LearningEpisodeTest {

    private static EpisodeParameters small(long seed) {
        return EpisodeParameters.builder()
                .joints(3).trainingCycles(300).exploitationCycles(50).neighborhoodMultiplier(2).seed(seed)
                .build();
    }

    @Test
    void sameSeed_givesIdenticalResults() {
        EpisodeOutcome a = LearningEpisode.run(small(42));
        EpisodeOutcome b = LearningEpisode.run(small(42));
        assertEquals(a.withoutTimes(), b.withoutTimes());
    }

    @Test
    void differentSeeds_giveDifferentResults() {
        EpisodeOutcome a = LearningEpisode.run(small(1));
        EpisodeOutcome b = LearningEpisode.run(small(2));
        assertNotEquals(a.meanError(), b.meanError());
    }

    @Test
    void detailedRun_hasTheSameResultAsTheRun() {
        EpisodeParameters p = small(7);
        assertEquals(LearningEpisode.run(p).withoutTimes(), LearningEpisode.runDetailed(p).outcome().withoutTimes());
    }

    @Test
    void detailedRun_keepsTheTrainingGoalsAndAnswers() {
        EpisodeParameters p = small(8);
        EpisodeRun run = LearningEpisode.runDetailed(p);
        PlanarArm arm = run.arm();
        ReachableZone zone = arm.reachableZone();
        assertEquals(PlanarArm.equalSegments(3, 50), arm);
        assertEquals(p.trainingCycles(), run.trainingEndPoints().size());
        assertEquals(p.exploitationCycles(), run.goals().size());
        assertEquals(p.exploitationCycles(), run.reachedPostures().size());
        assertTrue(run.trainingEndPoints().stream().allMatch(zone::contains));
        assertTrue(run.goals().stream().allMatch(zone::contains));
        assertEquals(p.trainingCycles(), run.learner().statistics().learningCycles());

        List<Point2> reached = run.reachedPoints();
        double[] errors = new double[reached.size()];
        for (int i = 0; i < errors.length; i++) {
            assertEquals(3, run.reachedPostures().get(i).length);
            errors[i] = GoalError.normalized(run.goals().get(i), reached.get(i), zone);
        }
        SampleSummary s = SampleSummary.of(errors);
        assertEquals(s.mean(), run.outcome().meanError(), 1e-15);
        assertEquals(s.median(), run.outcome().medianError(), 1e-15);
        assertEquals(s.std(), run.outcome().stdError(), 1e-15);
    }

    @Test
    void errors_areFractionsOfTheDiameter_andCountersAddUp() {
        EpisodeOutcome r = LearningEpisode.run(small(3));
        LearnerStatistics s = r.learner();
        assertTrue(r.meanError() >= 0 && r.meanError() <= 1, "mean " + r.meanError());
        assertTrue(r.medianError() >= 0 && r.medianError() <= 1, "median " + r.medianError());
        assertTrue(r.stdError() >= 0 && r.stdError() <= 1, "std " + r.stdError());
        assertTrue(s.contextsAlive() > 0);
        assertEquals(s.contextsAlive(), s.contextsCreated() - s.contextsDestroyed());
        assertTrue(s.endogenousKept() <= s.endogenousProposed());
        assertTrue(r.learningSeconds() >= 0 && r.exploitationSeconds() >= 0);
    }

    @Test
    void learnerConfig_followsTheParameters() {
        EpisodeParameters p = EpisodeParameters.builder()
                .joints(6).precisionRange(0.01).neighborhoodMultiplier(4).errorMargin(2).endogenousWeight(0.2)
                .seed(99).build();
        LearnerConfig c = LearningEpisode.learnerConfig(p);
        assertEquals(7, c.perceptions());
        assertEquals(2, c.errorMargin());
        assertEquals(0.01, c.precisionRange());
        assertEquals(4, c.neighborhoodMultiplier());
        assertEquals(0.2, c.endogenousWeight());
        assertEquals(0.1, c.learningWeight());
        assertEquals(SeededRandom.derive(99, LearningEpisode.LEARNER_STREAM), c.seed());
    }

    @Test
    void twoJoints_thousandCycles_beatsRandomPosturesClearly() {
        EpisodeParameters p = EpisodeParameters.builder()
                .joints(2).precisionRange(0.03).neighborhoodMultiplier(0).trainingCycles(1000)
                .exploitationCycles(200).seed(11).build();
        EpisodeOutcome r = LearningEpisode.run(p);

        PlanarArm arm = PlanarArm.equalSegments(2, 50);
        ReachableZone zone = arm.reachableZone();
        Exploration exploration = new Exploration(2, new SeededRandom(5));
        SeededRandom goals = new SeededRandom(6);
        int pairs = 2000;
        double sum = 0;
        for (int i = 0; i < pairs; i++) {
            sum += GoalError.normalized(zone.sample(GoalSampling.AREA, goals),
                    arm.endEffector(exploration.nextPosture()), zone);
        }
        double randomBaseline = sum / pairs;
        assertTrue(r.meanError() < randomBaseline / 10,
                "learnt mean error " + r.meanError() + " vs random postures " + randomBaseline);
    }

    @Test
    void learnerInverseModel_trainedOnTheEpisodesPostures_isTheEpisodesLearner() {
        EpisodeParameters p = EpisodeParameters.builder().joints(3).neighborhoodMultiplier(8).trainingCycles(200)
                .exploitationCycles(30).seed(5).build();
        EpisodeRun run = LearningEpisode.runDetailed(p);
        PlanarArm arm = run.arm();
        LearnerInverseModel model = new LearnerInverseModel("learner", arm, new LearnerInverseModel.Parameters(
                p.precisionRange(), p.neighborhoodMultiplier(), p.errorMargin(), p.endogenousWeight(),
                LearnerInverseModel.learnerSeed(p.seed())));
        assertEquals(LearningEpisode.learnerConfig(p), model.config());

        TrainingSet data = TrainingSet.forEpisode(arm, p.trainingCycles(), p.seed());
        assertEquals(run.trainingEndPoints(), data.endPoints());
        model.train(data);
        assertEquals(run.learner().snapshot(), model.snapshot());
        for (int i = 0; i < run.goals().size(); i++) {
            assertArrayEquals(run.reachedPostures().get(i), model.solve(run.goals().get(i)), "goal " + i);
        }
    }
}
