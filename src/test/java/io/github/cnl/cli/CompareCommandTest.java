package io.github.cnl.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

class CompareCommandTest {

    private final StringWriter out = new StringWriter();
    private final StringWriter err = new StringWriter();

    private int run(String... args) {
        CommandLine cli = CnlCommand.commandLine();
        cli.setOut(new PrintWriter(out, true));
        cli.setErr(new PrintWriter(err, true));
        String[] all = new String[args.length + 1];
        all[0] = "compare";
        System.arraycopy(args, 0, all, 1, args.length);
        return cli.execute(all);
    }

    private String firstErrorLine() {
        return err.toString().lines().findFirst().orElse("");
    }

    @Test
    void tinyRun_writesTheTableTheChartAndThePlan_andResumes(@TempDir Path dir) throws IOException {
        Path target = dir.resolve("cmp");
        String[] args = {"--joints", "2,3", "--episodes", "1", "--train", "60", "--exploit", "10",
            "--best-neighborhood", "2=4,3=2", "--goals", "radius", "--seed", "5", "--threads", "2", "-q",
            "--out", target.toString()};
        assertEquals(0, run(args), err.toString());
        List<String> lines = Files.readAllLines(target.resolve("compare.csv"));
        assertEquals(1 + 4 * 2, lines.size());
        assertTrue(Files.size(target.resolve("compare.png")) > 0);
        assertTrue(Files.readString(target.resolve("plan.txt")).contains("best_neighborhood=2=4.0,3=2.0\n"));
        assertTrue(out.toString().contains("8 rows"), out.toString());
        assertEquals("", err.toString());
        assertEquals(0, run(args), err.toString());
        assertEquals(lines, Files.readAllLines(target.resolve("compare.csv")), "a complete comparison runs nothing");
        args[9] = "2=4,3=6";
        assertEquals(2, run(args));
        assertTrue(err.toString().contains("another plan, made with --best-neighborhood 2=4.0,3=2.0 (not 2=4.0,3=6.0)"),
                err.toString());
    }

    @Test
    void severalTrainCounts_pairedNestedTrainingSets_andTheFiguresTheyCallFor(@TempDir Path dir) throws IOException {
        Path target = dir.resolve("cmp");
        assertEquals(0, run("--joints", "2,3", "--episodes", "2", "--train", "20,80", "--exploit", "10", "--methods",
                "nearest-neighbour", "--seed", "11", "-q", "--out", target.toString()), err.toString());
        List<String> lines = Files.readAllLines(target.resolve("compare.csv"));
        assertEquals("method,joints,attempts,train,episode,seed,mean_error,median_error,std_error,p95_error,solved_1mm,"
                + "solved_5mm,median_error_m,p95_error_m,train_s,query_ms,task,exploitation,"
                + "precision,neighborhood,error_margin,endogenous_weight,update_weighting,neighborhood_cap",
                lines.get(0));
        assertEquals(1 + 2 * 2 * 2, lines.size());
        Map<String, Double> error = new HashMap<>();
        Map<String, String> seed = new HashMap<>();
        for (String line : lines.subList(1, lines.size())) {
            String[] f = line.split(",");
            error.put(f[1] + "/" + f[3] + "/" + f[4], Double.parseDouble(f[6]));
            assertEquals(seed.computeIfAbsent(f[1] + "/" + f[4], k -> f[5]), f[5], "one seed per episode, any train");
        }
        for (String cell : List.of("2/%s/0", "2/%s/1", "3/%s/0", "3/%s/1")) {
            assertTrue(error.get(cell.formatted("80")) <= error.get(cell.formatted("20")),
                    "the 20 postures are the start of the 80, the goals the same: nearest neighbour can only gain, "
                    + cell + " " + error);
        }
        assertTrue(Files.size(target.resolve("compare.png")) > 0);
        assertTrue(Files.size(target.resolve("train.png")) > 0);
        assertFalse(Files.exists(target.resolve("attempts.png")));
        assertTrue(out.toString().contains("compare.png, train.png"), out.toString());
    }

    @Test
    void attemptsThatOmitZero_stillWriteTheRowsOfTheMethodsThatDoNotExecute_atZero(@TempDir Path dir)
            throws IOException {
        Path target = dir.resolve("cmp");
        assertEquals(0, run("--joints", "2", "--episodes", "1", "--train", "40", "--exploit", "4", "--methods",
                "nearest-neighbour,jacobian,closed-loop", "--attempts", "3", "-q", "--out", target.toString()),
                err.toString());
        List<String> methodsAndAttempts = Files.readAllLines(target.resolve("compare.csv")).stream().skip(1)
                .map(l -> l.split(",")[0] + "@" + l.split(",")[2]).toList();
        assertEquals(List.of("closed-loop@3", "jacobian@0", "nearest-neighbour@0"), methodsAndAttempts);
    }

    @Test
    void closedLoopAtSeveralAttempts_writesTheAttemptsFigure_andFiguresRedrawsTheSame(@TempDir Path dir)
            throws IOException {
        Path target = dir.resolve("cmp");
        assertEquals(0, run("--joints", "2", "--episodes", "1", "--train", "40", "--exploit", "4", "--methods",
                "nearest-neighbour,closed-loop", "--attempts", "0,1,2", "-q", "--out", target.toString()), err.toString());
        assertTrue(Files.size(target.resolve("attempts.png")) > 0);
        assertFalse(Files.exists(target.resolve("train.png")));
        CommandLine cli = CnlCommand.commandLine();
        StringWriter figuresOut = new StringWriter();
        cli.setOut(new PrintWriter(figuresOut, true));
        cli.setErr(new PrintWriter(err, true));
        Path again = dir.resolve("again");
        assertEquals(0, cli.execute("figures", "--in", target.toString(), "--out", again.toString()), err.toString());
        try (Stream<Path> files = Files.list(again)) {
            assertEquals(List.of("attempts.png", "compare.png"), files.map(f -> f.getFileName().toString()).sorted()
                    .toList());
        }
        assertTrue(figuresOut.toString().contains("(compare.png, attempts.png)"), figuresOut.toString());
        assertEquals(2, cli.execute("figures", "--in", dir.toString()));
        assertTrue(err.toString().contains("holds neither episodes.csv nor compare.csv"), err.toString());
    }

    @Test
    void outOfRangeValue_exitsWithUsageCodeAndAClearLine() {
        assertEquals(2, run("--joints", "1,3"));
        assertEquals("cnl compare: joints must be in [2, 9999], got 1 (see 'cnl compare --help')", firstErrorLine());
    }

    @Test
    void badEpisodes_exitsWithUsageCode() {
        assertEquals(2, run("--episodes", "0"));
        assertTrue(firstErrorLine().contains("--episodes must be >= 1, got 0"), firstErrorLine());
    }

    @Test
    void badPrecision_exitsWithUsageCode() {
        assertEquals(2, run("--precision", "2"));
        assertTrue(firstErrorLine().contains("precision must be in (0, 1], got 2.0"), firstErrorLine());
    }

    @Test
    void badNeighbourhood_exitsWithUsageCode() {
        assertEquals(2, run("--best-neighborhood", "2=-1"));
        assertTrue(firstErrorLine().contains("k_N of 2 joints must be finite and >= 0, got -1.0"), firstErrorLine());
    }

    @Test
    void unknownGoalSamplingOrMethod_exitsWithUsageCode() {
        assertEquals(2, run("--goals", "disk"));
        assertTrue(firstErrorLine().contains("'disk' is not one of area, radius"), firstErrorLine());
        assertEquals(2, run("--method", "magic"));
        assertTrue(err.toString().contains("method must be one of nearest-neighbour"), err.toString());
    }

    @Test
    void notANumberOrSeveralValuesForOne_exitsWithUsageCode() {
        assertEquals(2, run("--train", "many"));
        assertTrue(firstErrorLine().contains("--train"), firstErrorLine());
        assertEquals(2, run("--exploit", "100,200"));
        assertTrue(err.toString().contains("--exploit takes one value, got 2"), err.toString());
    }

    @Test
    void outputThatIsAFile_isRefusedBeforeAnyWork(@TempDir Path dir) throws IOException {
        Path file = Files.writeString(dir.resolve("taken"), "x");
        assertEquals(2, run("--joints", "2", "--episodes", "1", "--out", file.toString()));
        assertTrue(firstErrorLine().contains("exists and is not a directory"), firstErrorLine());
        assertEquals("x", Files.readString(file));
        assertFalse(Files.exists(dir.resolve("compare.csv")));
    }
}
