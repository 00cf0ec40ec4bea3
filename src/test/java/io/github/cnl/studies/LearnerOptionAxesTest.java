package io.github.cnl.studies;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.LearnerStatistics;
import io.github.cnl.core.model.UpdateWeighting;
import io.github.cnl.experiment.Cell;
import io.github.cnl.experiment.Grid;
import io.github.cnl.experiment.Measures;
import io.github.cnl.experiment.SeedPlan;
import io.github.cnl.experiment.Study;
import io.github.cnl.reach.Reacher;
import io.github.cnl.tasks.EpisodeOutcome;
import io.github.cnl.tasks.arm.PlanarArm;
import java.util.List;
import org.junit.jupiter.api.Test;

/** The update's weighting and the neighbourhood cap as settings of a sweep: out of the seed, into the learner. */
class LearnerOptionAxesTest {

    private static final SeedPlan SEEDS = new SeedPlan(21, 2);

    private static Grid.Builder grid() {
        return ArmStudies.sweepGrid().value(ArmAxes.JOINTS, 2).value(ArmAxes.NEIGHBORHOOD, 8.0)
                .value(ArmAxes.TRAIN, 150).value(ArmAxes.EXPLOIT, 20);
    }

    private static Cell cell(Grid.Builder grid) {
        return grid.build().cells().get(0);
    }

    @Test
    void theDefaults_areThePapersLearnerAndRunAsBefore() {
        Cell c = cell(grid());
        assertFalse(ArmStudies.learnerOptions(c));
        long seed = SEEDS.seed(c, 0);
        assertEquals(LearningEpisode.learnerConfig(ArmStudies.parameters(c, seed)),
                ArmStudies.episode(c, seed).learner());
        assertEquals("artificial", grid().build().text(ArmAxes.UPDATE_WEIGHTING));
    }

    @Test
    void thePlanarStudysEpisodeAndTheSweepsRow_giveTheSameValues() {
        // the sweep runs the task-generic episode of every cell: a planar cell's row holds the values
        // of the planar study's episode of its parameters, pair by pair
        for (double kN : new double[] {0, 8}) {
            Cell c = cell(grid().value(ArmAxes.JOINTS, 3).value(ArmAxes.NEIGHBORHOOD, kN));
            long seed = SEEDS.seed(c, 1);
            EpisodeOutcome planar = LearningEpisode.run(ArmStudies.parameters(c, seed));
            LearnerStatistics s = planar.learner();
            Measures row = ArmStudies.sweep().function().run(c, seed);
            double[] expected = {planar.meanError(), planar.medianError(), planar.stdError(), s.contextsAlive(),
                s.endogenousKept(), s.endogenousProposed(), s.meanNeighborhoodSize(), s.contextsCreated(),
                s.contextsDestroyed(), s.extensions(), s.goodPredictions(), s.badPredictions(), s.failedFits()};
            List<String> names = List.of("mean_error", "median_error", "std_error", "contexts", "endogenous_kept",
                    "endogenous_proposed", "mean_neighborhood", "created", "destroyed", "extensions", "good", "bad",
                    "failed_fits");
            for (int i = 0; i < expected.length; i++) {
                assertEquals(expected[i], row.get(names.get(i)), names.get(i) + " at k_N " + kN);
            }
        }
    }

    @Test
    void options_reachTheLearner_butNotTheSeed() {
        Cell paper = cell(grid());
        Cell options = cell(grid().value(ArmAxes.UPDATE_WEIGHTING, UpdateWeighting.ROW_WEIGHTS)
                .value(ArmAxes.NEIGHBORHOOD_CAP, 5));
        assertTrue(ArmStudies.learnerOptions(options));
        long seed = SEEDS.seed(options, 1);
        assertEquals(SEEDS.seed(paper, 1), seed, "a paired comparison: the same postures and goals");
        var config = ArmStudies.episode(options, seed).learner();
        assertEquals(UpdateWeighting.ROW_WEIGHTS, config.updateWeighting());
        assertEquals(5, config.neighborhoodCap());
        Measures m = ArmStudies.sweep().function().run(options, seed);
        assertEquals(ArmStudies.episode(options, seed).run().meanError(), m.get("mean_error"));
        assertNotEquals(ArmStudies.episode(paper, seed).run().meanError(), m.get("mean_error"));
    }

    @Test
    void aComparisonsLearners_takeTheOptions() {
        Cell c = ArmStudies.comparisonGrid().value(ArmAxes.JOINTS, 2)
                .value(ArmAxes.METHOD, AnswerMethods.LEARNER_WITHOUT_COOPERATION)
                .value(ArmAxes.UPDATE_WEIGHTING, UpdateWeighting.ROW_WEIGHTS).value(ArmAxes.NEIGHBORHOOD_CAP, 7)
                .build().cells().get(0);
        var episode = ((LearnerMethod) c.get(ArmAxes.METHOD)).episode(c, AnswerData.of(c, 3));
        assertEquals(UpdateWeighting.ROW_WEIGHTS, episode.learner().updateWeighting());
        assertEquals(7, episode.learner().neighborhoodCap());
    }

    @Test
    void theWeightingIsWrittenArtificialOrRows() {
        assertEquals(UpdateWeighting.ROW_WEIGHTS, ArmAxes.UPDATE_WEIGHTING.parse("rows"));
        assertEquals(UpdateWeighting.ARTIFICIAL_SITUATIONS, ArmAxes.UPDATE_WEIGHTING.parse("artificial"));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> ArmAxes.UPDATE_WEIGHTING.parse("weights"));
        assertTrue(e.getMessage().contains("artificial or rows"), e.getMessage());
    }

    @Test
    void aNegativeCap_isRefused() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> ArmAxes.NEIGHBORHOOD_CAP.parse("-1"));
        assertTrue(e.getMessage().contains("neighborhood"), e.getMessage());
    }

    @Test
    void jacobianExploitation_givesTheOptionsToBothOfItsLearners_andChangesItsRows() {
        Grid.Builder jacobian = grid().value(ArmAxes.EXPLOITATION, AnswerMethods.JACOBIAN_EXPLOITATION);
        Cell options = cell(jacobian.value(ArmAxes.UPDATE_WEIGHTING, UpdateWeighting.ROW_WEIGHTS)
                .value(ArmAxes.NEIGHBORHOOD_CAP, 1));
        Cell paper = cell(grid().value(ArmAxes.EXPLOITATION, AnswerMethods.JACOBIAN_EXPLOITATION));
        Study sweep = ArmStudies.sweep();
        sweep.function().check(options);
        Reacher reacher = LearntJacobianExploitation.reacher(options, PlanarArm.equalSegments(2, 50), 1, 5);
        for (LearnerConfig config : List.of(reacher.forwardModel().orElseThrow().config(),
                reacher.inverseLearner().orElseThrow().config())) {
            assertEquals(UpdateWeighting.ROW_WEIGHTS, config.updateWeighting());
            assertEquals(1, config.neighborhoodCap());
        }
        Reacher plain = LearntJacobianExploitation.reacher(paper, PlanarArm.equalSegments(2, 50), 1, 5);
        assertEquals(LearnerConfig.NO_NEIGHBORHOOD_CAP, plain.forwardModel().orElseThrow().config().neighborhoodCap());
        long seed = SEEDS.seed(options, 0);
        assertEquals(SEEDS.seed(paper, 0), seed, "a paired comparison: the same postures and goals");
        assertNotEquals(sweep.function().run(paper, seed).get("mean_error"),
                sweep.function().run(options, seed).get("mean_error"));
    }

    @Test
    void aComparisonsJacobianMethods_learnTheirForwardModelWithTheOptions() {
        for (AnswerMethod method : List.of(AnswerMethods.JACOBIAN, AnswerMethods.CLOSED_LOOP)) {
            Grid.Builder grid = ArmStudies.comparisonGrid().value(ArmAxes.JOINTS, 2).value(ArmAxes.METHOD, method)
                    .value(ArmAxes.NEIGHBORHOOD_CAP, 3);
            if (method.executes()) {
                grid.value(ArmAxes.ATTEMPTS, 2);
            }
            Cell c = grid.build().cells().get(0);
            ArmStudies.comparison(null).function().check(c);
            Reacher reacher = ReachingInverseModel.reacher(PlanarArm.equalSegments(2, 50), 1, c.get(ArmAxes.ATTEMPTS), 3, c);
            assertEquals(3, reacher.forwardModel().orElseThrow().config().neighborhoodCap(), method.name());
        }
    }
}
