package io.github.cnl.studies;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.cli.DemoCommand;
import io.github.cnl.experiment.Cell;
import io.github.cnl.experiment.EpisodeFunction;
import io.github.cnl.experiment.Grid;
import io.github.cnl.experiment.Plan;
import io.github.cnl.experiment.Row;
import io.github.cnl.experiment.SeedPlan;
import io.github.cnl.experiment.ShardSpec;
import io.github.cnl.experiment.TinySweeps;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Rows that say how they were made: the task, the exploitation or method, the attempts and the learner options. */
class ProvenanceColumnsTest {

    private static final SeedPlan SEEDS = new SeedPlan(5_113, 1);

    @Test
    void episodesRows_endWithTheTaskTheExploitationTheAttemptsAndTheLearnerOptions(@TempDir Path dir) throws Exception {
        Grid grid = ArmStudies.sweepGrid().value(ArmAxes.JOINTS, 4).value(ArmAxes.TASK, ArmTaskKind.SPATIAL)
                .value(ArmAxes.TRAIN, 40).value(ArmAxes.EXPLOIT, 5).value(ArmAxes.NEIGHBORHOOD_CAP, 3).build();
        Plan plan = new Plan(grid, SEEDS, ShardSpec.WHOLE);
        TinySweeps.run(plan, dir, 1);
        List<String> lines = Files.readAllLines(dir.resolve("episodes.csv"));
        assertTrue(lines.get(0).endsWith(",learning_s,exploitation_s,task,exploitation,attempts,update_weighting,"
                + "neighborhood_cap"), lines.get(0));
        assertTrue(lines.get(1).endsWith(",spatial,paper,0,artificial,3"), lines.get(1));
        Row row = plan.parseRow(lines.get(1));
        assertEquals(ArmTaskKind.SPATIAL, row.cell().get(ArmAxes.TASK), "the row's own columns give its settings");
        plan.checkMember(row);
    }

    @Test
    void compareRows_sayWhichKNTheLearnerTook(@TempDir Path dir) throws Exception {
        Grid grid = ArmStudies.comparisonGrid().values(ArmAxes.JOINTS, List.of(2, 3)).value(ArmAxes.TRAIN, 40)
                .value(ArmAxes.EXPLOIT, 5).values(ArmAxes.METHOD, List.of(AnswerMethods.NEAREST_NEIGHBOUR,
                        AnswerMethods.LEARNER_WITHOUT_COOPERATION, AnswerMethods.LEARNER_BEST_NEIGHBORHOOD))
                .value(ArmAxes.BEST_NEIGHBORHOOD, BestNeighborhoods.parse("2=4")).build();
        Plan plan = new Plan(grid, SEEDS, ShardSpec.WHOLE);
        TinySweeps.run(ArmStudies.comparison(null), plan, dir, 1);
        List<String> lines = Files.readAllLines(dir.resolve("compare.csv"));
        assertTrue(lines.get(0).endsWith(",train_s,query_ms,task,exploitation,precision,neighborhood,error_margin,"
                + "endogenous_weight,update_weighting,neighborhood_cap"), lines.get(0));
        List<String> kN = lines.stream().skip(1).map(l -> l.split(",", -1)[0] + "/" + l.split(",", -1)[1] + "="
                + l.split(",", -1)[19]).toList();
        assertEquals(List.of("learner-kN-best/2=4.0", "learner-kN-best/3=8.0", "learner-kN0/2=0.0", "learner-kN0/3=0.0",
                "nearest-neighbour/2=", "nearest-neighbour/3="), kN);
        String tampered = lines.get(1).replace(",4.0,1.0,", ",6.0,1.0,");
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> plan.parseRow(tampered));
        assertTrue(e.getMessage().contains("neighborhood"), e.getMessage());
    }

    @Test
    void theJacobianExploitation_readsTheNeighbourhoodInTheLearnerThatAnswers() {
        EpisodeFunction sweep = ArmStudies.sweep().function();
        for (int attempts : List.of(0, 2)) {
            double[] errors = new double[2];
            int i = 0;
            for (double kN : List.of(0.0, 8.0)) {
                Cell c = ArmStudies.sweepGrid().value(ArmAxes.JOINTS, 3).value(ArmAxes.TRAIN, 300)
                        .value(ArmAxes.EXPLOIT, 20).value(ArmAxes.EXPLOITATION, AnswerMethods.JACOBIAN_EXPLOITATION)
                        .value(ArmAxes.ATTEMPTS, attempts).value(ArmAxes.NEIGHBORHOOD, kN).build().cells().get(0);
                errors[i++] = sweep.run(c, SEEDS.seed(c, 0)).get("mean_error");
            }
            assertNotEquals(errors[0], errors[1], "k_N 0 and 8 at " + attempts + " attempts");
        }
    }

    @Test
    void theArmPicture_isOfARowOfItsOwnCsv_answeredByItsExploitation() {
        EpisodeFunction sweep = ArmStudies.sweep().function();
        for (ExploitationMethod exploitation : AnswerMethods.builtIn().exploitations()) {
            Cell c = ArmStudies.sweepGrid().value(ArmAxes.JOINTS, 3).value(ArmAxes.TRAIN, 200)
                    .value(ArmAxes.EXPLOIT, 15).value(ArmAxes.NEIGHBORHOOD, 8.0)
                    .value(ArmAxes.EXPLOITATION, exploitation).build().cells().get(0);
            long seed = SEEDS.seed(c, 0);
            double rowError = sweep.run(c, seed).get("mean_error");
            ArmPictures.Picture picture = ArmStudies.picture(c, seed);
            assertTrue(picture.subtitle().contains(String.format(Locale.ROOT, "mean goal error %.2f %%", 100 * rowError)),
                    exploitation + ": " + picture.subtitle() + " vs " + rowError);
            assertEquals(15, picture.postures().size());
        }
        assertTrue(DemoCommand.drawsSpatialArm(DemoCommand.pictured(DemoCommand.demoPlan(ArmTaskKind.SPATIAL))));
        assertFalse(DemoCommand.drawsSpatialArm(DemoCommand.pictured(DemoCommand.demoPlan(ArmTaskKind.SPATIAL,
                AnswerMethods.JACOBIAN_EXPLOITATION, 0))), "the 3-D picture shows the paper's answers only: not drawn for jacobian");
        Plan demo = DemoCommand.demoPlan(ArmTaskKind.PLANAR, AnswerMethods.JACOBIAN_EXPLOITATION, 0);
        assertEquals(8.0, DemoCommand.pictured(demo).get(ArmAxes.NEIGHBORHOOD));
        assertEquals(AnswerMethods.JACOBIAN_EXPLOITATION, DemoCommand.pictured(demo).get(ArmAxes.EXPLOITATION));
    }
}
