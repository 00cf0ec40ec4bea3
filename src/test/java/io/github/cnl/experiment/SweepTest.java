package io.github.cnl.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.tasks.arm.ExperienceParameters;
import io.github.cnl.tasks.arm.ExperienceResult;
import io.github.cnl.tasks.arm.LearningExperience;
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

/** Sweeps of the real learner on tiny configurations. */
class SweepTest {

    @TempDir
    static Path shared;

    /** The reference: the tiny grid, 2 episodes per cell, one thread, uninterrupted. */
    static Path reference;

    @TempDir
    Path dir;

    @BeforeAll
    static void runReference() throws Exception {
        reference = shared.resolve("reference");
        TinySweeps.run(TinySweeps.spec(TinySweeps.grid(), 2, ShardSpec.WHOLE), reference, 1);
    }

    @Test
    void reference_hasOneSortedRowPerExperienceAndOneSummaryLinePerCell() throws IOException {
        List<EpisodeRow> rows = EpisodesCsv.read(reference.resolve(EpisodesCsv.FILE_NAME)).rows();
        assertEquals(8, rows.size());
        List<String> lines = Files.readAllLines(reference.resolve(EpisodesCsv.FILE_NAME));
        assertEquals(EpisodeRow.HEADER, lines.get(0));
        for (int i = 0; i < rows.size(); i++) {
            assertEquals(rows.get(i).toCsvLine(), lines.get(i + 1));
        }
        assertEquals(5, Files.readAllLines(reference.resolve(SummaryCsv.FILE_NAME)).size());
    }

    @Test
    void rows_holdTheLearnersResultForTheDerivedSeed() throws IOException {
        EpisodeRow row = EpisodesCsv.read(reference.resolve(EpisodesCsv.FILE_NAME)).rows().get(3);
        assertEquals(new SeedPlan(42, 2).seed(row.cell(), row.episode()), row.seed());
        ExperienceResult again = LearningExperience.run(row.cell().parameters(row.seed()));
        assertEquals(again.meanError(), row.meanError());
        assertEquals(again.contexts(), row.contexts());
        assertEquals(again.endogenousKept(), row.endogenousKept());
    }

    @Test
    void files_sameWhateverThreadCountAndListOrder() throws Exception {
        ParameterGrid reordered = TinySweeps.grid(List.of(3, 2), List.of(4.0, 0.0));
        TinySweeps.run(TinySweeps.spec(reordered, 2, ShardSpec.WHOLE), dir, 2);
        assertEquals(TinySweeps.episodes(reference), TinySweeps.episodes(dir));
        assertEquals(TinySweeps.summary(reference), TinySweeps.summary(dir));
    }

    @Test
    void resume_afterPartialFileWithHalfLine_givesTheUninterruptedResult() throws Exception {
        List<String> lines = Files.readAllLines(reference.resolve(EpisodesCsv.FILE_NAME));
        // as an interrupted run leaves it: rows in finishing order, the last one cut off
        String partial = lines.get(0) + "\n" + lines.get(5) + "\n" + lines.get(2) + "\n" + lines.get(7) + "\n"
                + lines.get(3).substring(0, lines.get(3).length() / 2);
        Files.createDirectories(dir);
        Files.writeString(dir.resolve(EpisodesCsv.FILE_NAME), partial, StandardCharsets.UTF_8);
        Sweep sweep = Sweep.prepare(TinySweeps.spec(TinySweeps.grid(), 2, ShardSpec.WHOLE), dir, false);
        assertEquals(5, sweep.missing().size());
        Sweep.Outcome outcome = sweep.run(ExperienceRunner.learning(), 2, Progress.silent());
        assertEquals(3, outcome.reused());
        assertEquals(5, outcome.ran());
        assertEquals(Files.readAllLines(reference.resolve(EpisodesCsv.FILE_NAME)).subList(0, 1),
                Files.readAllLines(dir.resolve(EpisodesCsv.FILE_NAME)).subList(0, 1));
        assertEquals(TinySweeps.episodes(reference), TinySweeps.episodes(dir));
        assertEquals(TinySweeps.summary(reference), TinySweeps.summary(dir));
    }

    @Test
    void resume_afterAFailedExperience_keepsFinishedRowsAndRunsOnlyTheRest() throws Exception {
        SweepSpec spec = TinySweeps.spec(TinySweeps.grid(), 2, ShardSpec.WHOLE);
        AtomicInteger calls = new AtomicInteger();
        ExperienceRunner failsOnThird = p -> {
            if (calls.incrementAndGet() == 3) {
                throw new IllegalStateException("simulated crash");
            }
            return LearningExperience.run(p);
        };
        ExperienceFailure failure = assertThrows(ExperienceFailure.class,
                () -> Sweep.prepare(spec, dir, false).run(failsOnThird, 1, Progress.silent()));
        assertTrue(failure.getMessage().contains("simulated crash"), failure.getMessage());
        assertEquals(2, EpisodesCsv.read(dir.resolve(EpisodesCsv.FILE_NAME)).rows().size());
        assertFalse(Files.exists(dir.resolve(SummaryCsv.FILE_NAME)));

        List<ExperienceParameters> ranAgain = new ArrayList<>();
        Sweep.Outcome outcome = Sweep.prepare(spec, dir, false).run(p -> {
            synchronized (ranAgain) {
                ranAgain.add(p);
            }
            return LearningExperience.run(p);
        }, 2, Progress.silent());
        assertEquals(6, ranAgain.size());
        assertEquals(6, outcome.ran());
        assertEquals(TinySweeps.episodes(reference), TinySweeps.episodes(dir));
        assertEquals(TinySweeps.summary(reference), TinySweeps.summary(dir));
    }

    @Test
    void rerun_complete_runsNothing() throws Exception {
        copyReferenceTo(dir);
        Sweep sweep = Sweep.prepare(TinySweeps.spec(TinySweeps.grid(), 2, ShardSpec.WHOLE), dir, false);
        assertEquals(List.of(), sweep.missing());
        Sweep.Outcome outcome = sweep.run(p -> {
            throw new AssertionError("nothing should run");
        }, 1, Progress.silent());
        assertEquals(8, outcome.reused());
        assertEquals(Files.readAllLines(reference.resolve(EpisodesCsv.FILE_NAME)),
                Files.readAllLines(dir.resolve(EpisodesCsv.FILE_NAME)));
    }

    @Test
    void rerun_otherGrid_keepsMatchingRowsAndSummarisesTheRequestedGrid() throws Exception {
        copyReferenceTo(dir);
        ParameterGrid other = TinySweeps.grid(List.of(2), List.of(0.0, 8.0));
        Sweep sweep = Sweep.prepare(TinySweeps.spec(other, 3, ShardSpec.WHOLE), dir, false);
        // 2 joints k_N 0 has episodes 0 and 1 already; needs its episode 2 and all of k_N 8
        assertEquals(4, sweep.missing().size());
        Sweep.Outcome outcome = sweep.run(ExperienceRunner.learning(), 2, Progress.silent());
        assertEquals(2, outcome.reused());
        List<EpisodeRow> rows = EpisodesCsv.read(dir.resolve(EpisodesCsv.FILE_NAME)).rows();
        assertEquals(8 + 4, rows.size());
        assertEquals(List.of(0.0, 8.0), outcome.summaries().stream().map(s -> s.cell().neighborhood()).toList());
        assertEquals(List.of(3, 3), outcome.summaries().stream().map(CellSummary::episodes).toList());
        assertEquals(3, Files.readAllLines(dir.resolve(SummaryCsv.FILE_NAME)).size());
        List<String> kept = TinySweeps.episodes(dir);
        assertTrue(kept.containsAll(TinySweeps.episodes(reference)));
    }

    @Test
    void rerun_otherSeed_isRefusedBeforeRunning() throws Exception {
        copyReferenceTo(dir);
        SweepSpec otherSeed = new SweepSpec(TinySweeps.grid(), new SeedPlan(43, 2), ShardSpec.WHOLE);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> Sweep.prepare(otherSeed, dir, false));
        assertTrue(e.getMessage().contains("--seed"), e.getMessage());
    }

    @Test
    void fresh_replacesTheRowsThere() throws Exception {
        copyReferenceTo(dir);
        ParameterGrid one = TinySweeps.grid(List.of(2), List.of(0.0));
        Sweep.prepare(TinySweeps.spec(one, 1, ShardSpec.WHOLE), dir, true)
                .run(ExperienceRunner.learning(), 1, Progress.silent());
        assertEquals(1, EpisodesCsv.read(dir.resolve(EpisodesCsv.FILE_NAME)).rows().size());
    }

    @Test
    void shards_mergedEqualTheWhole() throws Exception {
        List<Path> parts = new ArrayList<>();
        for (int i = 1; i <= 3; i++) {
            Path part = dir.resolve("part" + i);
            Sweep.Outcome outcome = TinySweeps.run(TinySweeps.spec(TinySweeps.grid(), 2, new ShardSpec(i, 3)), part, 1);
            assertEquals(i == 3 ? 2 : 3, outcome.ran());
            parts.add(part);
        }
        Path merged = dir.resolve("merged");
        EpisodeMerge.Outcome outcome = EpisodeMerge.prepare(merged, parts).write();
        assertEquals(8, outcome.rows());
        assertEquals(0, outcome.duplicates());
        assertEquals(TinySweeps.episodes(reference), TinySweeps.episodes(merged));
        assertEquals(TinySweeps.summary(reference), TinySweeps.summary(merged));
    }

    @Test
    void prepare_badOutput_writesNothing() throws IOException {
        Path file = dir.resolve("file");
        Files.writeString(file, "x");
        SweepSpec spec = TinySweeps.spec(TinySweeps.grid(), 1, ShardSpec.WHOLE);
        assertThrows(IllegalArgumentException.class, () -> Sweep.prepare(spec, file, false));
        assertThrows(IllegalArgumentException.class, () -> Sweep.prepare(spec, file.resolve("sub"), false));
        try (var files = Files.list(dir)) {
            assertEquals(List.of(file), files.toList());
        }
    }

    @Test
    void prepare_createsNothingUntilRun() throws Exception {
        Path out = dir.resolve("a").resolve("b");
        Sweep sweep = Sweep.prepare(TinySweeps.spec(TinySweeps.grid(List.of(2), List.of(0.0)), 1, ShardSpec.WHOLE),
                out, false);
        assertFalse(Files.exists(dir.resolve("a")));
        sweep.run(ExperienceRunner.learning(), 1, Progress.silent());
        assertTrue(Files.isRegularFile(out.resolve(EpisodesCsv.FILE_NAME)));
    }

    private static void copyReferenceTo(Path target) throws IOException {
        Files.createDirectories(target);
        for (String name : List.of(EpisodesCsv.FILE_NAME, SummaryCsv.FILE_NAME)) {
            Files.copy(reference.resolve(name), target.resolve(name));
        }
    }
}
