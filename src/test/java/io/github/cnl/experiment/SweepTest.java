package io.github.cnl.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.studies.ArmAxes;
import io.github.cnl.studies.ArmStudies;
import io.github.cnl.studies.EpisodeParameters;
import io.github.cnl.tasks.EpisodeOutcome;
import io.github.cnl.studies.LearningEpisode;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Sweeps of the real learner on tiny configurations, into directories. */
class SweepTest {

    /** The sweep's episode of the built-in exploitations, which the tests' functions wrap. */
    private static final EpisodeFunction PAPER = TinySweeps.STUDY.function();

    @TempDir
    static Path shared;

    /** The reference: the tiny grid, 2 episodes per cell, one thread, uninterrupted. */
    static Path reference;

    @TempDir
    Path dir;

    private static Plan plan(int episodes) {
        return TinySweeps.plan(TinySweeps.grid(), episodes, ShardSpec.WHOLE);
    }

    @BeforeAll
    static void runReference() throws Exception {
        reference = shared.resolve("reference");
        TinySweeps.run(plan(2), reference, 1);
    }

    @Test
    void reference_hasOneSortedRowPerEpisodeOneSummaryLinePerCellAndItsPlan() throws IOException {
        List<String> lines = Files.readAllLines(reference.resolve("episodes.csv"));
        assertEquals(9, lines.size());
        assertEquals(ArmStudies.sweepSchema().headerLine(), lines.get(0));
        List<PlannedEpisode> planned = plan(2).allEpisodes();
        for (int i = 0; i < planned.size(); i++) {
            Row row = plan(2).parseRow(lines.get(i + 1));
            assertEquals(planned.get(i).key(), row.key());
            assertEquals(planned.get(i).seed(), row.seed());
        }
        assertEquals(5, Files.readAllLines(reference.resolve(SummaryCsv.FILE_NAME)).size());
        assertEquals(plan(2), PlanFile.read(reference.resolve(PlanFile.NAME), n -> ArmStudies.sweepSchema()));
    }

    @Test
    void rows_holdTheLearnersResultForTheDerivedSeed() throws IOException {
        Row row = RowsCsv.read(reference.resolve("episodes.csv"), plan(2)).rows().get(3);
        EpisodeOutcome again = LearningEpisode.run(ArmStudies.parameters(row.cell(), row.seed()));
        assertEquals(again.meanError(), row.get("mean_error"));
        assertEquals(again.learner().contextsAlive(), row.get("contexts"));
        assertEquals(again.learner().endogenousKept(), row.get("endogenous_kept"));
    }

    @Test
    void files_sameWhateverThreadCountAndListOrder() throws Exception {
        TinySweeps.run(TinySweeps.plan(TinySweeps.grid(List.of(3, 2), List.of(4.0, 0.0)), 2, ShardSpec.WHOLE), dir, 2);
        assertEquals(TinySweeps.episodes(reference), TinySweeps.episodes(dir));
        assertEquals(TinySweeps.summary(reference), TinySweeps.summary(dir));
    }

    @Test
    void resume_afterATornLastRow_repairsItSaysSoAndGivesTheUninterruptedResult() throws Exception {
        List<String> lines = Files.readAllLines(reference.resolve("episodes.csv"));
        // as a killed run leaves it: rows in finishing order, the last one cut off
        String partial = lines.get(0) + "\n" + lines.get(5) + "\n" + lines.get(2) + "\n" + lines.get(7) + "\n"
                + lines.get(3).substring(0, lines.get(3).length() / 2);
        copyReferenceTo(dir);
        Files.writeString(dir.resolve("episodes.csv"), partial, StandardCharsets.UTF_8);
        try (Sweep sweep = Sweep.prepare(TinySweeps.STUDY, plan(2), dir, false)) {
            assertEquals(5, sweep.missing().size());
            assertEquals(1, sweep.notes().size());
            assertTrue(sweep.notes().get(0).contains("last line (line 5) was cut off"), sweep.notes().get(0));
            Sweep.Outcome outcome = sweep.run(2, Progress.silent());
            assertEquals(3, outcome.reused());
            assertEquals(5, outcome.ran());
        }
        assertEquals(TinySweeps.episodes(reference), TinySweeps.episodes(dir));
        assertEquals(TinySweeps.summary(reference), TinySweeps.summary(dir));
    }

    @Test
    void resume_aTornRowInTheMiddle_isRefusedWithItsLineNumber() throws Exception {
        copyReferenceTo(dir);
        List<String> lines = new ArrayList<>(Files.readAllLines(dir.resolve("episodes.csv")));
        lines.set(4, lines.get(4).substring(0, 25));
        Files.write(dir.resolve("episodes.csv"), lines);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> Sweep.prepare(TinySweeps.STUDY, plan(2), dir, false));
        assertTrue(e.getMessage().contains("line 5 is damaged"), e.getMessage());
    }

    @Test
    void resume_afterAFailedEpisode_keepsFinishedRowsAndRunsOnlyTheRest() throws Exception {
        AtomicInteger calls = new AtomicInteger();
        EpisodeFunction failsOnThird = (cell, seed) -> {
            if (calls.incrementAndGet() == 3) {
                throw new IllegalStateException("simulated crash");
            }
            return PAPER.run(cell, seed);
        };
        EpisodeFailure failure = assertThrows(EpisodeFailure.class,
                () -> TinySweeps.run(TinySweeps.sweep(failsOnThird), plan(2), dir, 1));
        assertTrue(failure.getMessage().contains("simulated crash"), failure.getMessage());
        assertEquals(2, RowsCsv.read(dir.resolve("episodes.csv"), plan(2)).rows().size());
        assertFalse(Files.exists(dir.resolve(SummaryCsv.FILE_NAME)));

        List<EpisodeParameters> ranAgain = new ArrayList<>();
        Sweep.Outcome outcome = TinySweeps.run(TinySweeps.sweep((cell, seed) -> {
            synchronized (ranAgain) {
                ranAgain.add(ArmStudies.parameters(cell, seed));
            }
            return PAPER.run(cell, seed);
        }), plan(2), dir, 2);
        assertEquals(6, ranAgain.size());
        assertEquals(6, outcome.ran());
        assertEquals(TinySweeps.episodes(reference), TinySweeps.episodes(dir));
        assertEquals(TinySweeps.summary(reference), TinySweeps.summary(dir));
    }

    @Test
    void rerun_complete_runsNothingAndChangesNothing() throws Exception {
        copyReferenceTo(dir);
        Sweep.Outcome outcome = TinySweeps.run(TinySweeps.sweep((cell, seed) -> {
            throw new AssertionError("nothing should run");
        }), plan(2), dir, 1);
        assertEquals(8, outcome.reused());
        assertEquals(Files.readAllLines(reference.resolve("episodes.csv")), Files.readAllLines(dir.resolve("episodes.csv")));
        assertEquals(Files.readAllLines(reference.resolve(SummaryCsv.FILE_NAME)),
                Files.readAllLines(dir.resolve(SummaryCsv.FILE_NAME)));
    }

    @Test
    void rerun_otherSeedOrOtherGridOrOtherShard_isRefusedBeforeRunning() throws Exception {
        copyReferenceTo(dir);
        List<Plan> others = List.of(new Plan(TinySweeps.grid(), new SeedPlan(43, 2), ShardSpec.WHOLE),
                TinySweeps.plan(TinySweeps.grid(List.of(2), List.of(0.0, 4.0)), 2, ShardSpec.WHOLE),
                TinySweeps.plan(ArmStudies.sweepGrid().parse(ArmAxes.JOINTS, "2,3").parse(ArmAxes.NEIGHBORHOOD, "0,4")
                        .value(ArmAxes.TRAIN, 60).value(ArmAxes.EXPLOIT, 20).build(), 2, ShardSpec.WHOLE),
                TinySweeps.plan(TinySweeps.grid(), 2, new ShardSpec(1, 2)));
        List<String> expected = List.of("--seed 42 (not 43)", "--joints 2,3 (not 2)", "--train 50 (not 60)",
                "--shard 1/1 (not 1/2)");
        for (int i = 0; i < others.size(); i++) {
            Plan other = others.get(i);
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                    () -> Sweep.prepare(TinySweeps.STUDY, other, dir, false));
            assertTrue(e.getMessage().contains("holds the rows of another plan, made with " + expected.get(i)),
                    e.getMessage());
        }
        assertEquals(Files.readAllLines(reference.resolve("episodes.csv")), Files.readAllLines(dir.resolve("episodes.csv")));
    }

    @Test
    void rerun_moreEpisodes_runsOnlyTheNewOnes() throws Exception {
        copyReferenceTo(dir);
        Sweep.Outcome outcome = TinySweeps.run(plan(3), dir, 2);
        assertEquals(8, outcome.reused());
        assertEquals(4, outcome.ran());
        assertEquals(12, outcome.rows().size());
        assertEquals(3, PlanFile.read(dir.resolve(PlanFile.NAME), n -> ArmStudies.sweepSchema()).seeds().episodes());
        assertTrue(TinySweeps.episodes(dir).containsAll(TinySweeps.episodes(reference)));
    }

    @Test
    void rerun_fewerEpisodes_keepsTheRowsSaysSoAndTheSummaryCoversThemAll() throws Exception {
        copyReferenceTo(dir);
        try (Sweep sweep = Sweep.prepare(TinySweeps.STUDY, plan(1), dir, false)) {
            assertEquals(List.of(), sweep.missing());
            assertEquals(1, sweep.notes().size());
            assertTrue(sweep.notes().get(0).startsWith("kept the 4 rows of episode 1 already in"), sweep.notes().get(0));
            assertEquals(2, sweep.plan().seeds().episodes());
            sweep.run(1, Progress.silent());
        }
        assertEquals(TinySweeps.episodes(reference), TinySweeps.episodes(dir));
        assertEquals(TinySweeps.summary(reference), TinySweeps.summary(dir), "summary.csv agrees with episodes.csv");
        assertEquals(2, PlanFile.read(dir.resolve(PlanFile.NAME), n -> ArmStudies.sweepSchema()).seeds().episodes());
    }

    @Test
    void rowsWithoutAPlanFile_areRefused() throws Exception {
        copyReferenceTo(dir);
        Files.delete(dir.resolve(PlanFile.NAME));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> Sweep.prepare(TinySweeps.STUDY, plan(2), dir,
                false)).getMessage().contains("has no plan.txt beside it"));
    }

    @Test
    void aSecondWriter_isRefusedWhileTheFirstHoldsTheDirectory() throws Exception {
        try (Sweep first = Sweep.prepare(TinySweeps.STUDY, plan(1), dir, false)) {
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                    () -> Sweep.prepare(TinySweeps.STUDY, plan(1), dir, false));
            assertTrue(e.getMessage().contains("is in use by another cnl run"), e.getMessage());
            first.run(1, Progress.silent());
        }
        try (Sweep again = Sweep.prepare(TinySweeps.STUDY, plan(1), dir, false)) {
            assertEquals(List.of(), again.missing());
        }
    }

    @Test
    void fresh_replacesTheRowsOfItsOwnPlan_andRefusesAnotherPlansRows() throws Exception {
        copyReferenceTo(dir);
        Plan one = TinySweeps.plan(TinySweeps.grid(List.of(2), List.of(0.0)), 1, ShardSpec.WHOLE);
        String rows = Files.readString(dir.resolve("episodes.csv"));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> Sweep.prepare(TinySweeps.STUDY, one, dir, true));
        assertTrue(e.getMessage().contains("holds the rows of another plan"), e.getMessage());
        assertEquals(rows, Files.readString(dir.resolve("episodes.csv")));
        Path own = dir.resolve("own");
        TinySweeps.run(one, own, 1);
        try (Sweep sweep = Sweep.prepare(TinySweeps.STUDY, one, own, true)) {
            assertEquals(1, sweep.missing().size());
            sweep.run(1, Progress.silent());
        }
        assertEquals(1, RowsCsv.read(own.resolve("episodes.csv"), one).rows().size());
    }

    @Test
    void shards_mergedEqualTheWhole() throws Exception {
        List<Path> parts = new ArrayList<>();
        for (int i = 1; i <= 3; i++) {
            Path part = dir.resolve("part" + i);
            Sweep.Outcome outcome = TinySweeps.run(TinySweeps.plan(TinySweeps.grid(), 2, new ShardSpec(i, 3)), part, 1);
            assertEquals(i == 3 ? 2 : 3, outcome.ran());
            parts.add(part);
        }
        Path merged = dir.resolve("merged");
        try (Merge merge = Merge.prepare(ArmStudies.byName(null), merged, parts)) {
            Merge.Outcome outcome = merge.write();
            assertEquals(8, outcome.rows());
            assertEquals(8, outcome.planned());
            assertEquals(0, outcome.duplicates());
        }
        assertEquals(TinySweeps.episodes(reference), TinySweeps.episodes(merged));
        assertEquals(TinySweeps.summary(reference), TinySweeps.summary(merged));
        assertEquals(Files.readString(reference.resolve(PlanFile.NAME)), Files.readString(merged.resolve(PlanFile.NAME)));
    }

    @Test
    void prepare_badOutput_createsNothing() throws IOException {
        Path file = dir.resolve("file");
        Files.writeString(file, "x");
        Path blocked = dir.resolve("blocked");
        Files.createDirectories(blocked.resolve("episodes.csv"));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> Sweep.prepare(TinySweeps.STUDY, plan(1), file,
                false)).getMessage().contains("exists and is not a directory"));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> Sweep.prepare(TinySweeps.STUDY, plan(1),
                file.resolve("sub"), false)).getMessage().contains("is not a directory"));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> Sweep.prepare(TinySweeps.STUDY, plan(1), blocked,
                false)).getMessage().contains("episodes.csv is a directory"));
        try (var files = Files.list(dir)) {
            assertEquals(2, files.count());
        }
        try (var files = Files.list(blocked)) {
            assertEquals(1, files.count());
        }
    }

    @Test
    void prepare_aRefusedCell_createsNothing() {
        Study strict = new Study(TinySweeps.STUDY.schema(), new EpisodeFunction() {
            @Override
            public Measures run(Cell cell, long seed) {
                return PAPER.run(cell, seed);
            }

            @Override
            public void check(Cell cell) {
                throw new IllegalArgumentException("refused " + cell.get(ArmAxes.JOINTS));
            }
        }, List.of());
        Path out = dir.resolve("a").resolve("b");
        assertEquals("refused 2", assertThrows(IllegalArgumentException.class,
                () -> Sweep.prepare(strict, plan(1), out, false)).getMessage());
        assertFalse(Files.exists(dir.resolve("a")));
    }

    private static void copyReferenceTo(Path target) throws IOException {
        Files.createDirectories(target);
        for (String name : List.of("episodes.csv", SummaryCsv.FILE_NAME, PlanFile.NAME)) {
            Files.copy(reference.resolve(name), target.resolve(name));
        }
    }
}
