package io.github.cnl.experiment.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

class CompareCommandTest {

    private final StringWriter out = new StringWriter();
    private final StringWriter err = new StringWriter();

    private int run(String... args) {
        CommandLine cli = new CommandLine(new CompareCommand());
        cli.setOut(new PrintWriter(out, true));
        cli.setErr(new PrintWriter(err, true));
        return cli.execute(args);
    }

    private String firstErrorLine() {
        return err.toString().lines().findFirst().orElse("");
    }

    @Test
    void tinyRun_writesTheTableAndTheChart(@TempDir Path dir) throws IOException {
        Path target = dir.resolve("cmp");
        int code = run("--joints", "2,3", "--episodes", "1", "--train", "60", "--exploit", "10",
                "--best-neighborhood", "2=4,3=2", "--goals", "radius", "--seed", "5", "--threads", "2",
                "--out", target.toString());
        assertEquals(0, code, err.toString());
        List<String> lines = Files.readAllLines(target.resolve("compare.csv"));
        assertEquals(1 + 4 * 2, lines.size());
        assertTrue(Files.size(target.resolve("compare.png")) > 0);
        assertTrue(out.toString().contains("8 rows"), out.toString());
        assertEquals("", err.toString());
    }

    @Test
    void outOfRangeValue_exitsWithUsageCodeAndAClearLine() {
        assertEquals(2, run("--joints", "1,3"));
        assertEquals("joints must be >= 2, got 1", firstErrorLine());
    }

    @Test
    void badEpisodes_exitsWithUsageCode() {
        assertEquals(2, run("--episodes", "0"));
        assertEquals("episodes must be >= 1, got 0", firstErrorLine());
    }

    @Test
    void badPrecision_exitsWithUsageCode() {
        assertEquals(2, run("--precision", "2"));
        assertEquals("precisionRange must be in (0, 1], got 2.0", firstErrorLine());
    }

    @Test
    void badNeighbourhood_exitsWithUsageCode() {
        assertEquals(2, run("--best-neighborhood", "2=-1"));
        assertEquals("neighborhoodMultiplier must be finite and >= 0, got -1.0", firstErrorLine());
    }

    @Test
    void unknownGoalSampling_exitsWithUsageCode() {
        assertEquals(2, run("--goals", "disk"));
        assertTrue(firstErrorLine().contains("goals must be area or radius, got 'disk'"), firstErrorLine());
    }

    @Test
    void notANumber_exitsWithUsageCode() {
        assertEquals(2, run("--train", "many"));
        assertTrue(firstErrorLine().contains("--train"), firstErrorLine());
    }
}
