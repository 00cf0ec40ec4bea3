package io.github.cnl.studies;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.experiment.Cell;
import io.github.cnl.experiment.Merge;
import io.github.cnl.experiment.Plan;
import io.github.cnl.experiment.Row;
import io.github.cnl.experiment.Schema;
import io.github.cnl.experiment.SeedPlan;
import io.github.cnl.experiment.ShardSpec;
import io.github.cnl.experiment.Sweep;
import io.github.cnl.experiment.TinySweeps;
import io.github.cnl.tasks.EpisodeOutcome;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.stream.Collectors;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The comparison of inverse models, run by the engine on a tiny protocol. */
class ComparisonStudyTest {

    @TempDir
    static Path shared;

    static Plan plan;
    static Sweep.Outcome outcome;

    @BeforeAll
    static void runTinyComparison() throws Exception {
        plan = new Plan(ArmStudies.comparisonGrid().parse(ArmAxes.JOINTS, "2,3").value(ArmAxes.TRAIN, 60)
                .value(ArmAxes.EXPLOIT, 10).parse(ArmAxes.BEST_NEIGHBORHOOD, "2=4,3=2").build(), new SeedPlan(5, 2),
                ShardSpec.WHOLE);
        outcome = TinySweeps.run(ArmStudies.comparison(null), plan, shared.resolve("one"), 1);
    }

    @Test
    void rows_oneSortedRowPerMethodArmAndEpisode() throws Exception {
        List<String> lines = Files.readAllLines(shared.resolve("one").resolve("compare.csv"));
        assertEquals("method,joints,attempts,train,episode,seed,mean_error,median_error,std_error,p95_error,solved_1mm,"
                + "solved_5mm,median_error_m,p95_error_m,train_s,query_ms,task,exploitation,"
                + "precision,neighborhood,error_margin,endogenous_weight,update_weighting,neighborhood_cap",
                lines.get(0));
        assertEquals(1 + 4 * 2 * 2, lines.size());
        assertTrue(lines.get(1).startsWith("damped-least-squares,2,0,60,0,"), lines.get(1));
        assertTrue(lines.get(16).startsWith("nearest-neighbour,3,0,60,1,"), lines.get(16));
    }

    @Test
    void everyMethodOfAnEpisode_sharesItsSeed() {
        Map<String, List<Long>> seeds = outcome.rows().stream().collect(Collectors.groupingBy(
                r -> r.cell().get(ArmAxes.JOINTS) + "/" + r.episode(), Collectors.mapping(Row::seed, Collectors.toList())));
        assertEquals(4, seeds.size());
        seeds.values().forEach(s -> assertEquals(1, s.stream().distinct().count(), s.toString()));
    }

    @Test
    void learnerRows_areExactlyTheSweepsLearningEpisodesOfTheSameSeed() {
        for (Row row : outcome.rows()) {
            AnswerMethod m = row.cell().get(ArmAxes.METHOD);
            if (m != AnswerMethods.LEARNER_WITHOUT_COOPERATION && m != AnswerMethods.LEARNER_BEST_NEIGHBORHOOD) {
                continue;
            }
            int joints = row.cell().get(ArmAxes.JOINTS);
            double kN = m == AnswerMethods.LEARNER_WITHOUT_COOPERATION ? 0 : joints == 2 ? 4 : 2;
            Cell sweepCell = ArmStudies.sweepGrid().value(ArmAxes.JOINTS, joints).value(ArmAxes.NEIGHBORHOOD, kN)
                    .value(ArmAxes.TRAIN, 60).value(ArmAxes.EXPLOIT, 10).build().cells().get(0);
            long seed = plan.seeds().seed(sweepCell, row.episode());
            assertEquals(seed, row.seed(), "the sweep's seed of the same arm");
            EpisodeParameters p = ArmStudies.parameters(sweepCell, seed);
            EpisodeOutcome expected = LearningEpisode.run(p);
            assertEquals(expected.meanError(), row.get("mean_error"), row.toString());
            assertEquals(expected.medianError(), row.get("median_error"));
            assertEquals(expected.stdError(), row.get("std_error"));
        }
    }

    @Test
    void sameFilesWhateverTheThreads_andShardsMergeIntoTheSame() throws Exception {
        Path two = shared.resolve("two");
        TinySweeps.run(ArmStudies.comparison(null), plan, two, 2);
        Schema schema = ArmStudies.comparisonSchema();
        assertEquals(2, schema.wallTimeColumns());
        assertEquals(TinySweeps.withoutWallTimes(shared.resolve("one").resolve("compare.csv"), schema),
                TinySweeps.withoutWallTimes(two.resolve("compare.csv"), schema));
        Path a = shared.resolve("a");
        Path b = shared.resolve("b");
        TinySweeps.run(ArmStudies.comparison(null), plan.withShard(new ShardSpec(1, 2)), a, 1);
        TinySweeps.run(ArmStudies.comparison(null), plan.withShard(new ShardSpec(2, 2)), b, 1);
        Path merged = shared.resolve("merged");
        try (Merge m = Merge.prepare(ArmStudies.byName(null), merged, List.of(a, b))) {
            assertEquals(16, m.write().rows());
        }
        assertEquals(TinySweeps.withoutWallTimes(shared.resolve("one").resolve("compare.csv"), schema),
                TinySweeps.withoutWallTimes(merged.resolve("compare.csv"), schema));
    }

    @Test
    void resultView_readsARowByName() {
        Row row = outcome.rows().get(0);
        ComparisonResult r = ComparisonResult.of(row);
        assertEquals("damped-least-squares", r.method());
        assertEquals(2, r.joints());
        assertEquals(row.get("mean_error"), r.meanError());
        assertEquals(row.seed(), r.seed());
    }

    @Test
    void methods_namedAsInTheCsv() {
        assertEquals(AnswerMethods.LEARNER_WITHOUT_COOPERATION, AnswerMethods.builtIn().named("learner-kN0"));
        String names = "nearest-neighbour, damped-least-squares, learner-kN0, learner-kN-best, jacobian, closed-loop"
                + " (learner: learner-kN-best)";
        assertEquals(names, AnswerMethods.builtIn().names());
        assertEquals("method must be one of " + names + ", got 'magic'", assertThrows(IllegalArgumentException.class, () -> AnswerMethods.builtIn().named("magic"))
                        .getMessage());
    }
}
