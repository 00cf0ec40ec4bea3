package io.github.cnl.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.experiment.PlanFile;
import io.github.cnl.experiment.TinySweeps;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The Slurm recipe of {@code experiments/cluster}, run as plain local processes: each array task of
 * {@code sweep-array.sh} with its {@code SLURM_ARRAY_TASK_ID}, then {@code merge.sh}; the merged
 * result equals, byte for byte but for the wall-time columns, the same preset run on one machine.
 */
class ClusterRecipeTest {

    private static final Path CLUSTER = Path.of("experiments", "cluster").toAbsolutePath();
    private static final int SHARDS = 3;

    @TempDir
    Path dir;

    private String cnl() {
        return Path.of(System.getProperty("java.home"), "bin", "java") + " -cp " + System.getProperty("java.class.path")
                + " io.github.cnl.cli.CnlCommand";
    }

    private String run(Map<String, String> env, String... command) throws IOException, InterruptedException {
        ProcessBuilder pb = new ProcessBuilder(command).directory(dir.toFile()).redirectErrorStream(true);
        pb.environment().putAll(env);
        pb.environment().put("CNL", cnl());
        Process p = pb.start();
        String output = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertTrue(p.waitFor(120, TimeUnit.SECONDS), "finished: " + String.join(" ", command));
        assertEquals(0, p.exitValue(), String.join(" ", command) + ":\n" + output);
        return output;
    }

    @Test
    void arrayTasksThenMerge_giveTheSingleMachineResult() throws Exception {
        Path preset = dir.resolve("tiny.args");
        Files.writeString(preset, String.join("\n", "# a tiny sweep", "sweep", "--joints 2,3", "--neighborhood 0,4",
                "--train 50", "--exploit 20", "--episodes 2", "--seed 42", "-q") + "\n");
        for (int task = 1; task <= SHARDS; task++) {
            run(Map.of("SLURM_ARRAY_TASK_ID", Integer.toString(task), "SLURM_ARRAY_TASK_COUNT",
                    Integer.toString(SHARDS), "SLURM_CPUS_PER_TASK", "1", "PRESET", preset.toString(), "OUT", "shards"),
                    "bash", CLUSTER.resolve("sweep-array.sh").toString());
            assertTrue(Files.isRegularFile(dir.resolve("shards").resolve("shard-" + task).resolve("episodes.csv")));
        }
        String merged = run(Map.of("OUT", "shards", "MERGED", "merged"), "bash", CLUSTER.resolve("merge.sh").toString());
        assertTrue(merged.contains("merged 8 rows from 3 files (0 duplicates dropped); the plan has 8 episodes, all in"),
                merged);
        run(Map.of(), "bash", "-c", "$CNL @" + preset + " --threads 2 --out whole");

        Path one = dir.resolve("whole");
        Path joined = dir.resolve("merged");
        assertEquals(TinySweeps.episodes(one), TinySweeps.episodes(joined));
        assertEquals(TinySweeps.summary(one), TinySweeps.summary(joined));
        assertEquals(Files.readString(one.resolve(PlanFile.NAME)), Files.readString(joined.resolve(PlanFile.NAME)));
        assertEquals(9, Files.readAllLines(joined.resolve("episodes.csv")).size());
    }

    @Test
    void arrayTaskWithoutItsId_refusesToStart() throws Exception {
        ProcessBuilder pb = new ProcessBuilder("bash", CLUSTER.resolve("sweep-array.sh").toString())
                .directory(dir.toFile()).redirectErrorStream(true);
        pb.environment().remove("SLURM_ARRAY_TASK_ID");
        Process p = pb.start();
        String output = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertTrue(p.waitFor(30, TimeUnit.SECONDS));
        assertTrue(p.exitValue() != 0 && output.contains("sbatch --array"), output);
        assertEquals(List.of(), Files.list(dir).toList());
    }
}
