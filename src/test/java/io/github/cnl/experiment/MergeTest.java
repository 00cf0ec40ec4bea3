package io.github.cnl.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.studies.ArmStudies;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.function.Function;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Merging the directories of shards, with a fake episode that needs no learner. */
class MergeTest {

    /** An episode whose mean error is a function of its seed: fast and deterministic. */
    private static final Study STUDY = TinySweeps.sweep((cell, seed) -> TinySweeps.measures(Math.abs(seed % 1000)
            / 1e4));
    private static final Function<String, Study> STUDIES = name -> name.equals(ArmStudies.SWEEP) ? STUDY
            : ArmStudies.byName(null).apply(name);

    @TempDir
    Path dir;

    private Path shard(Plan plan, String name) throws Exception {
        Path out = dir.resolve(name);
        TinySweeps.run(STUDY, plan, out, 1);
        return out;
    }

    private static Plan plan(long seed, ShardSpec shard) {
        return new Plan(TinySweeps.grid(), new SeedPlan(seed, 3), shard);
    }

    private Merge.Outcome merge(Path out, List<Path> inputs) throws IOException {
        try (Merge m = Merge.prepare(STUDIES, out, inputs)) {
            return m.write();
        }
    }

    @Test
    void shardsAndTheOutputsOwnRows_mergedOnceEach() throws Exception {
        Path a = shard(plan(1, new ShardSpec(1, 2)), "a");
        Path b = shard(plan(1, new ShardSpec(2, 2)), "b");
        Path out = dir.resolve("out");
        Merge.Outcome first = merge(out, List.of(a));
        assertEquals(6, first.rows());
        assertEquals(12, first.planned());
        Merge.Outcome second = merge(out, List.of(b.resolve("episodes.csv"), a));
        assertEquals(12, second.rows());
        assertEquals(6, second.duplicates());
        Path whole = shard(plan(1, ShardSpec.WHOLE), "whole");
        assertEquals(Files.readAllLines(whole.resolve("episodes.csv")), Files.readAllLines(out.resolve("episodes.csv")));
        assertEquals(Files.readAllLines(whole.resolve(SummaryCsv.FILE_NAME)),
                Files.readAllLines(out.resolve(SummaryCsv.FILE_NAME)));
        assertEquals(Files.readString(whole.resolve(PlanFile.NAME)), Files.readString(out.resolve(PlanFile.NAME)));
    }

    @Test
    void shardsOfDifferentPlans_areRefusedWritingNothing() throws Exception {
        Path a = shard(plan(1, new ShardSpec(1, 2)), "a");
        Path b = shard(plan(2, new ShardSpec(2, 2)), "b");
        Path out = dir.resolve("out");
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> merge(out, List.of(a, b)));
        assertTrue(e.getMessage().contains("are of different plans (--seed 1 (not 2))"), e.getMessage());
        assertFalse(Files.exists(out));
        Path c = shard(new Plan(TinySweeps.grid(List.of(2), List.of(0.0)), new SeedPlan(1, 3), ShardSpec.WHOLE), "c");
        assertTrue(assertThrows(IllegalArgumentException.class, () -> merge(out, List.of(a, c))).getMessage()
                .contains("--joints 2,3 (not 2)"));
    }

    @Test
    void aShardWithATornLastRow_isRefusedNotDroppedSilently() throws Exception {
        Path a = shard(plan(1, new ShardSpec(1, 2)), "a");
        Path rows = a.resolve("episodes.csv");
        String text = Files.readString(rows);
        Files.writeString(rows, text.substring(0, text.length() - 20));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> merge(dir.resolve("out"), List.of(a)));
        assertTrue(e.getMessage().contains("ends with a row cut off by an interrupted run (line 7)"), e.getMessage());
    }

    @Test
    void inputsWithoutAPlan_orConflicting_areRefused() throws Exception {
        Path a = shard(plan(1, ShardSpec.WHOLE), "a");
        Path bare = dir.resolve("bare");
        Files.createDirectories(bare);
        Files.copy(a.resolve("episodes.csv"), bare.resolve("episodes.csv"));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> merge(dir.resolve("out"), List.of(bare)))
                .getMessage().contains("has no plan.txt"));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> merge(dir.resolve("out"),
                List.of(dir.resolve("nowhere")))).getMessage().contains("no such directory or file"));

        Path b = shard(plan(1, ShardSpec.WHOLE), "b");
        List<String> lines = Files.readAllLines(b.resolve("episodes.csv"));
        String[] f = lines.get(1).split(",", -1);
        f[11] = "0.5";
        lines.set(1, String.join(",", f));
        Files.write(b.resolve("episodes.csv"), lines);
        assertTrue(assertThrows(IllegalArgumentException.class, () -> merge(dir.resolve("out"), List.of(a, b)))
                .getMessage().contains("conflicting rows"));
    }
}
