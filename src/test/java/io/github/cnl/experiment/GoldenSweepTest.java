package io.github.cnl.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.studies.ArmAxes;
import io.github.cnl.studies.ArmStudies;
import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A seeded end-to-end sweep of the real learner compared with a committed golden file: 2 joints,
 * ρ 0.03 and 0.05, k_N 2 and 4, 300 learning and 20 exploitation cycles, 2 episodes, seed 42; its
 * {@code episodes.csv} without the two wall-time columns. The grid is chosen so that every row
 * exercises every rule: extensions, good and bad judgements, destructions as useless, creations
 * among neighbours, and cooperation (endogenous situations kept).
 */
class GoldenSweepTest {

    static final String GOLDEN = "golden-episodes.csv";
    static final Path SOURCE = Path.of("src", "test", "resources", "io", "github", "cnl", "experiment", GOLDEN);
    static final String HOW_TO_REGENERATE = "the tiny seeded sweep no longer matches " + SOURCE + ". If the"
            + " learner's or the arm study's behaviour changed on purpose, regenerate the golden file with"
            + " 'mvn -B -ntp test -Dtest=GoldenSweepTest -Dcnl.golden.update=true', check the diff and commit it;"
            + " otherwise a change broke determinism or the learner";

    /** The counters each golden row must show at least once: one per rule. */
    static final List<String> RULES = List.of("extensions", "good", "bad", "destroyed", "created", "mean_neighborhood",
            "endogenous_kept");

    @TempDir
    Path dir;

    static Plan plan() {
        Grid grid = ArmStudies.sweepGrid().value(ArmAxes.JOINTS, 2).parse(ArmAxes.PRECISION, "0.03,0.05")
                .parse(ArmAxes.NEIGHBORHOOD, "2,4").value(ArmAxes.TRAIN, 300).value(ArmAxes.EXPLOIT, 20).build();
        return new Plan(grid, new SeedPlan(42, 2), ShardSpec.WHOLE);
    }

    @Test
    void tinySeededSweep_matchesTheGoldenEpisodes() throws Exception {
        Sweep.Outcome outcome = TinySweeps.run(plan(), dir, 2);
        List<String> actual = TinySweeps.episodes(dir);
        if (Boolean.getBoolean("cnl.golden.update")) {
            Files.writeString(SOURCE, String.join("\n", actual) + "\n", StandardCharsets.UTF_8);
        }
        assertEquals(golden(), actual, HOW_TO_REGENERATE);
        assertEquals(8, outcome.rows().size());
        for (Row row : outcome.rows()) {
            for (String rule : RULES) {
                assertTrue(row.get(rule) > 0, rule + " is 0 in " + row.key() + ": the golden run must exercise it");
            }
        }
    }

    private List<String> golden() throws IOException {
        if (Boolean.getBoolean("cnl.golden.update")) {
            return Files.readAllLines(SOURCE);
        }
        try (InputStream in = GoldenSweepTest.class.getResourceAsStream(GOLDEN)) {
            if (in == null) {
                throw new AssertionError("missing test resource " + GOLDEN + ": " + HOW_TO_REGENERATE);
            }
            return new String(in.readAllBytes(), StandardCharsets.UTF_8).lines().toList();
        }
    }
}
