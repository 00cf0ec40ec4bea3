package io.github.cnl.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A seeded end-to-end sweep of the real learner compared with a committed golden file: the tiny grid
 * (2 and 3 joints, k_N 0 and 4, 50 learning and 20 exploitation cycles, 2 episodes, seed 42), its
 * {@code episodes.csv} without the two wall-time columns.
 */
class GoldenSweepTest {

    static final String GOLDEN = "golden-episodes.csv";
    static final Path SOURCE = Path.of("src", "test", "resources", "io", "github", "cnl", "experiment", GOLDEN);
    static final String HOW_TO_REGENERATE = "the tiny seeded sweep no longer matches " + SOURCE + ". If the"
            + " learner's or the arm study's behaviour changed on purpose, regenerate the golden file with"
            + " 'mvn -B -ntp test -Dtest=GoldenSweepTest -Dcnl.golden.update=true', check the diff and commit it;"
            + " otherwise a change broke determinism or the learner";

    @TempDir
    Path dir;

    @Test
    void tinySeededSweep_matchesTheGoldenEpisodes() throws Exception {
        SweepSpec spec = TinySweeps.spec(TinySweeps.grid(), 2, ShardSpec.WHOLE);
        TinySweeps.run(spec, dir, 2);
        List<String> actual = TinySweeps.episodes(dir);
        if (Boolean.getBoolean("cnl.golden.update")) {
            Files.writeString(SOURCE, String.join("\n", actual) + "\n", StandardCharsets.UTF_8);
        }
        assertEquals(golden(), actual, HOW_TO_REGENERATE);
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
