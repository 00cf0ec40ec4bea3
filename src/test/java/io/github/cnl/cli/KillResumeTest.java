package io.github.cnl.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.experiment.TinySweeps;
import io.github.cnl.studies.ArmStudies;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/**
 * A sweep killed with SIGKILL in the middle of its run (a separate process), then resumed: the
 * finished rows are kept, the lock of the dead process does not block, and the result equals an
 * uninterrupted run but for the wall times.
 */
class KillResumeTest {

    private static final String[] GRID = {"sweep", "--joints", "2", "--neighborhood", "0:14:2", "--train", "400",
        "--exploit", "20", "--episodes", "2", "--seed", "7", "--threads", "1", "-q"};

    @TempDir
    Path dir;

    private static int cnl(StringWriter err, String... args) {
        CommandLine cl = CnlCommand.commandLine();
        cl.setOut(new PrintWriter(new StringWriter(), true));
        cl.setErr(new PrintWriter(err, true));
        return cl.execute(args);
    }

    private static String[] with(String... more) {
        String[] all = Arrays.copyOf(GRID, GRID.length + more.length);
        System.arraycopy(more, 0, all, GRID.length, more.length);
        return all;
    }

    @Test
    void killedSweep_resumesToTheUninterruptedResult() throws Exception {
        Path killed = dir.resolve("killed");
        List<String> command = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-cp", System.getProperty("java.class.path"), CnlCommand.class.getName()));
        command.addAll(List.of(with("--out", killed.toString())));
        Process sweep = new ProcessBuilder(command).redirectErrorStream(true)
                .redirectOutput(ProcessBuilder.Redirect.DISCARD).start();
        Path rows = killed.resolve("episodes.csv");
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(120);
        while (lines(rows) < 4 && sweep.isAlive() && System.nanoTime() < deadline) {
            Thread.sleep(20);
        }
        sweep.destroyForcibly().waitFor(30, TimeUnit.SECONDS);
        int kept = lines(rows) - 1;
        assertTrue(kept >= 3 && kept < 16, "killed after " + kept + " of 16 rows");

        StringWriter err = new StringWriter();
        assertEquals(0, cnl(err, with("--out", killed.toString())), err.toString());
        assertEquals(0, cnl(new StringWriter(), with("--out", dir.resolve("whole").toString())));
        assertEquals(withoutTimes(dir.resolve("whole").resolve("episodes.csv")), withoutTimes(rows));
        assertEquals(withoutTimes(dir.resolve("whole").resolve("summary.csv")), withoutTimes(killed.resolve("summary.csv")));
    }

    private static int lines(Path file) throws Exception {
        return Files.exists(file) ? (int) Files.readString(file).chars().filter(c -> c == '\n').count() : 0;
    }

    private static List<String> withoutTimes(Path file) throws Exception {
        if (file.getFileName().toString().equals("episodes.csv")) {
            return TinySweeps.withoutWallTimes(file, ArmStudies.sweepSchema());
        }
        List<String> out = new ArrayList<>();
        for (String line : Files.readAllLines(file)) {
            String[] f = line.split(",", -1);
            out.add(String.join(",", Arrays.copyOf(f, f.length - 4)));
        }
        return out;
    }
}
