package io.github.cnl.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.experiment.DirectoryLock;
import io.github.cnl.experiment.SummaryCsv;
import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import picocli.CommandLine;

/** The command line run in-process with captured streams and the real learner on tiny configurations. */
class CnlCommandTest {

    private static final String TINY = "--train 50 --exploit 20";

    @TempDir
    Path dir;

    private record Result(int code, String out, String err) {
        List<String> errLines() {
            return err.isEmpty() ? List.of() : List.of(err.split("\\R"));
        }
    }

    private static Result cnl(String args) {
        return cnl(args.isBlank() ? new String[0] : args.trim().split("\\s+"));
    }

    private static Result cnl(String... args) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        CommandLine cl = CnlCommand.commandLine();
        cl.setOut(new PrintWriter(out, true));
        cl.setErr(new PrintWriter(err, true));
        int code = cl.execute(args);
        return new Result(code, out.toString(), err.toString());
    }

    private String out() {
        return dir.resolve("out").toString();
    }

    @ParameterizedTest
    @ValueSource(strings = {
        "sweep --out OUT --bogus",
        "sweep --out OUT --joints 0",
        "sweep --out OUT --joints 2,x",
        "sweep --out OUT --joints 2,,3",
        "sweep --out OUT --precision 2",
        "sweep --out OUT --precision 0.01,2",
        "sweep --out OUT --neighborhood 0:16:0",
        "sweep --out OUT --neighborhood -1",
        "sweep --out OUT --goals area,disk",
        "sweep --out OUT --episodes 0",
        "sweep --out OUT --threads 0",
        "sweep --out OUT --shard 0/2",
        "sweep --out OUT --shard 3/2",
        "sweep --out OUT --shard half",
        "sweep --out OUT --train 0",
        "sweep --out OUT --endogenous-weight 1",
        "sweep --out OUT --train 100,x",
        "run --joints 0",
        "run --joints 2,3",
        "run --joints 1",
        "run --precision 2",
        "run --goals disk",
        "run --joints two",
        "run --episodes 0",
        "run --bogus",
        "run --attempts -1",
        "run --exploitation newton",
        "run --attempts 2",
        "sweep --out OUT --attempts -1",
        "sweep --out OUT --exploitation newton",
        "demo --out OUT --attempts -1",
        "demo --out OUT --exploitation newton",
        "compare --out OUT --attempts -1",
        "compare --out OUT --methods closed-loop --attempts 0",
        "compare --out OUT --methods newton",
        "compare --out OUT --exploitation newton",
        "merge --out OUT",
        "merge --out OUT nowhere",
        "figures --in OUT",
        "figures",
        "demo --out OUT --threads 0",
        "reproduce --out OUT --threads 0",
        "reproduce --out OUT --shard 1/0",
        "nosuchcommand",
        "compare --out OUT --joints 1,3",
        "compare --out OUT --exploit 10,20",
        "compare --out OUT --method nearest",
        "merge --out OUT --bogus x",
    })
    void badOptions_oneLineOnStderr_exitTwo_nothingCreated(String args) {
        Result r = cnl(args.replace("OUT", out()));
        assertEquals(CnlCommand.USAGE, r.code(), r.err());
        assertEquals(1, r.errLines().size(), r.err());
        assertTrue(r.err().startsWith("cnl"), r.err());
        assertTrue(r.err().contains("--help"), r.err());
        assertEquals("", r.out());
        assertFalse(Files.exists(dir.resolve("out")));
    }

    @Test
    void badOption_messageSaysWhatAndWhereToLook() {
        Result r = cnl("sweep", "--out", out(), "--joints", "0");
        assertEquals("cnl sweep: joints must be in [2, 9999], got 0 (see 'cnl sweep --help')", r.err().strip());
        Result range = cnl("sweep", "--out", out(), "--precision", "0.01,2");
        assertEquals("cnl sweep: precision must be in (0, 1], got 2.0 (see 'cnl sweep --help')", range.err().strip());
        Result list = cnl("sweep", "--out", out(), "--neighborhood", "0:16:x");
        assertEquals("cnl sweep: --neighborhood: malformed list '0:16:x': 'x' is not a decimal number"
                + " (see 'cnl sweep --help')", list.err().strip());
        Result unknown = cnl("run", "--jionts", "3");
        assertEquals("cnl run: Unknown options: '--jionts', '3' (see 'cnl run --help')", unknown.err().strip());
    }

    @Test
    void unwritableOut_refusedBeforeAnythingRunsWithOneLineSayingWhy() throws IOException {
        Path file = dir.resolve("file");
        Files.writeString(file, "x");
        List<String> why = new ArrayList<>(List.of("exists and is not a directory", "is not a directory"));
        List<Path> bad = new ArrayList<>(List.of(file, file.resolve("sub")));
        if (Files.isDirectory(Path.of("/proc", "self"))) {
            bad.add(Path.of("/proc", "x"));
            why.add("cannot create directory /proc/x: ");
        }
        for (String command : List.of("sweep", "compare", "reproduce", "demo")) {
            for (int i = 0; i < bad.size(); i++) {
                Result r = cnl(command, "--out", bad.get(i).toString(), "--joints", "2", "--train", "50", "--exploit",
                        "20");
                if (command.equals("reproduce") || command.equals("demo")) {
                    r = cnl(command, "--out", bad.get(i).toString());
                }
                assertEquals(CnlCommand.USAGE, r.code(), command + " " + r.err());
                assertEquals(1, r.errLines().size(), r.err());
                assertTrue(r.err().contains(why.get(i)), r.err());
            }
        }
        assertEquals("x", Files.readString(file));
    }

    @Test
    void aSecondWriterIntoTheSameOut_getsOneLineAndExitTwo() throws Exception {
        Path out = dir.resolve("out");
        Files.createDirectories(out);
        try (var lock = DirectoryLock.acquire(out)) {
            Result r = cnl("sweep --quiet --joints 2 --episodes 1 " + TINY + " --out " + out);
            assertEquals(CnlCommand.USAGE, r.code());
            assertEquals(1, r.errLines().size(), r.err());
            assertTrue(r.err().contains("is in use by another cnl run"), r.err());
        }
        assertFalse(Files.exists(out.resolve("episodes.csv")));
    }

    @Test
    void noSubcommand_printsUsageAndExitsTwo() {
        Result r = cnl("");
        assertEquals(CnlCommand.USAGE, r.code());
        assertTrue(r.err().contains("sweep") && r.err().contains("reproduce") && r.err().contains("demo"), r.err());
    }

    @Test
    void help_listsTheSubcommands() {
        Result r = cnl("--help");
        assertEquals(0, r.code());
        for (String sub : List.of("run", "sweep", "merge", "figures", "reproduce", "compare", "demo")) {
            assertTrue(r.out().contains(sub), r.out());
        }
    }

    @Test
    void run_printsOneLinePerEpisodeThenMeanAndStd() {
        Result r = cnl("run --joints 2 --episodes 3 --threads 2 " + TINY);
        assertEquals(0, r.code(), r.err());
        List<String> lines = List.of(r.out().split("\\R"));
        assertTrue(lines.get(0).startsWith("joints=2 "), lines.get(0));
        assertTrue(lines.get(1).startsWith("episode"), lines.get(1));
        assertEquals(2 + 1 + 3 + 2, lines.size(), r.out());
        assertTrue(lines.get(6).strip().startsWith("mean"), lines.get(6));
        assertTrue(lines.get(7).strip().startsWith("std"), lines.get(7));
    }

    @Test
    void run_takesTheJacobianExploitationAndTheClosedLoop() {
        Result paper = cnl("run --joints 2 --episodes 2 " + TINY);
        Result closed = cnl("run --joints 2 --episodes 2 --exploitation jacobian --attempts 3 " + TINY);
        assertEquals(0, closed.code(), closed.err());
        assertEquals(paper.out().split("\\R").length, closed.out().split("\\R").length, closed.out());
        assertNotEquals(paper.out().split("\\R")[3], closed.out().split("\\R")[3], closed.out());
    }

    @Test
    void run_sameSeedsAsTheSweepOfThatCell() throws IOException {
        Result run = cnl("run --joints 2 --episodes 2 --seed 9 " + TINY);
        Result sweep = cnl("sweep --quiet --joints 2 --episodes 2 --seed 9 " + TINY + " --out " + out());
        assertEquals(0, sweep.code(), sweep.err());
        List<String> rows = Files.readAllLines(dir.resolve("out").resolve("episodes.csv"));
        assertEquals(3, rows.size());
        for (String row : rows.subList(1, 3)) {
            assertTrue(run.out().contains(row.split(",")[10]), run.out());
        }
    }

    @Test
    void sweep_writesBothFilesAndPrintsTheSummary() throws IOException {
        Result r = cnl("sweep --joints 2,3 --neighborhood 0,4 --episodes 2 --threads 2 " + TINY + " --out " + out());
        assertEquals(0, r.code(), r.err());
        assertEquals("cnl sweep: running 8 of 8 episodes on 2 threads into " + out(), r.errLines().get(0));
        assertTrue(r.errLines().get(r.errLines().size() - 1).startsWith("sweep: 8/8 episodes (100%), "),
                "a progress line off a terminal: " + r.err());
        Path episodes = dir.resolve("out").resolve("episodes.csv");
        assertEquals(9, Files.readAllLines(episodes).size());
        assertTrue(Files.readAllLines(dir.resolve("out").resolve(SummaryCsv.FILE_NAME)).get(0).startsWith("joints,"));
        assertTrue(r.out().contains("error %"), r.out());
        assertEquals(4 + 2 + 2, r.out().split("\\R").length, r.out());

        Result again = cnl("sweep --joints 3,2 --neighborhood 4,0 --episodes 2 " + TINY + " --out " + out());
        assertEquals(0, again.code(), again.err());
        assertEquals(List.of("cnl sweep: running 0 of 8 episodes on 1 threads into " + out() + " (8 already there)"),
                again.errLines());

        Result quiet = cnl("sweep --quiet --joints 3,2 --neighborhood 4,0 --episodes 1 " + TINY + " --out " + out());
        assertEquals(0, quiet.code(), quiet.err());
        assertTrue(quiet.err().startsWith("cnl sweep: kept the 4 rows of episode 1"), quiet.err());
        Result smaller = cnl("sweep --quiet --joints 2 --neighborhood 4,0 --episodes 2 " + TINY + " --out " + out());
        assertEquals(CnlCommand.USAGE, smaller.code());
        assertEquals(List.of("cnl sweep: " + out() + " holds the rows of another plan, made with --joints 2,3 (not 2):"
                + " resume with the same options, or use another --out (see 'cnl sweep --help')"), smaller.errLines());
    }

    @Test
    void shardsThenMerge_equalTheWholeSweep() throws IOException {
        String grid = "--quiet --joints 2 --neighborhood 0,4 --episodes 2 " + TINY;
        assertEquals(0, cnl("sweep " + grid + " --out " + dir.resolve("whole")).code());
        List<String> inputs = new ArrayList<>();
        for (int i = 1; i <= 2; i++) {
            Path part = dir.resolve("part" + i);
            assertEquals(0, cnl("sweep " + grid + " --shard " + i + "/2 --out " + part).code());
            inputs.add(part.toString());
        }
        Result merge = cnl("merge --out " + dir.resolve("merged") + " " + String.join(" ", inputs));
        assertEquals(0, merge.code(), merge.err());
        assertTrue(merge.out().contains("merged 4 rows from 2 files (0 duplicates dropped); the plan has 4 episodes,"
                + " all in"), merge.out());
        assertEquals(outcomes(dir.resolve("whole")), outcomes(dir.resolve("merged")));
    }

    @Test
    void merge_conflict_exitsTwoWithOneLine() throws IOException {
        String grid = "--quiet --joints 2 --episodes 1 " + TINY;
        assertEquals(0, cnl("sweep " + grid + " --seed 1 --out " + dir.resolve("a")).code());
        assertEquals(0, cnl("sweep " + grid + " --seed 2 --out " + dir.resolve("b")).code());
        Result r = cnl("merge --out " + out() + " " + dir.resolve("a") + " " + dir.resolve("b"));
        assertEquals(CnlCommand.USAGE, r.code());
        assertEquals(1, r.errLines().size(), r.err());
        assertTrue(r.err().contains("are of different plans (--seed 1 (not 2))"), r.err());
        assertFalse(Files.exists(dir.resolve("out")));
    }

    @Test
    void figures_unregisteredWithoutAWriter_callsTheWriterWithOne() throws IOException {
        CommandLine without = CnlCommand.commandLine(Optional.empty());
        without.setErr(new PrintWriter(new StringWriter()));
        assertEquals(CnlCommand.USAGE, without.execute("figures", "--in", out()));
        List<Path[]> calls = new ArrayList<>();
        CommandLine cl = CnlCommand.commandLine(
                Optional.of((in, outDir) -> {
                    calls.add(new Path[] {in, outDir});
                    return List.of();
                }));
        cl.setOut(new PrintWriter(new StringWriter()));
        cl.setErr(new PrintWriter(new StringWriter()));
        assertEquals(0, cl.execute(("sweep --quiet --joints 2 --episodes 1 " + TINY + " --out " + out()).split(" ")));
        assertEquals(0, cl.execute("figures", "--in", out()));
        assertEquals(1, calls.size());
        assertEquals(dir.resolve("out").resolve("figures"), calls.get(0)[1]);
    }

    @Test
    void figures_paperFigures_drawTheTinySweepsPngs() throws IOException {
        CommandLine cl = CnlCommand.commandLine();
        StringWriter out = new StringWriter();
        cl.setOut(new PrintWriter(out, true));
        cl.setErr(new PrintWriter(new StringWriter(), true));
        assertEquals(0, cl.execute(("sweep --quiet --joints 2,3 --neighborhood 0,4 --episodes 2 " + TINY + " --out "
                + out()).split(" ")));
        Path figures = dir.resolve("figs");
        assertEquals(0, cl.execute("figures", "--in", out(), "--out", figures.toString()), out.toString());
        try (var files = Files.list(figures)) {
            List<Path> pngs = files.filter(f -> f.toString().endsWith(".png")).toList();
            assertTrue(pngs.size() >= 2, pngs.toString());
            for (Path png : pngs) {
                assertTrue(Files.size(png) > 1000, png.toString());
            }
        }
        assertTrue(out.toString().contains("figures:  " + figures), out.toString());
        assertTrue(Files.size(figures.resolve("arm-2-joints-e0-arm.png")) > 1000,
                "the first episode replayed from its seed and drawn");
        assertTrue(Files.isRegularFile(figures.resolve("arm-2-joints-e0-contexts-xy.png")));
    }

    private static List<String> outcomes(Path d) throws IOException {
        List<String> lines = new ArrayList<>();
        for (String line : Files.readAllLines(d.resolve("episodes.csv"))) {
            lines.add(line.substring(0, nthComma(line, 24)));
        }
        return lines;
    }

    private static int nthComma(String line, int n) {
        int at = -1;
        for (int i = 0; i < n; i++) {
            at = line.indexOf(',', at + 1);
        }
        return at;
    }

    @Test
    void quiet_silencesTheInfoLogLinesOfTheFigures() throws IOException {
        Path sweep = dir.resolve("out");
        assertEquals(0, cnl("sweep --quiet --joints 2 --neighborhood 4 --episodes 1 " + TINY + " --out " + sweep).code());
        java.util.logging.Logger root = java.util.logging.Logger.getLogger("");
        List<java.util.logging.LogRecord> records = new ArrayList<>();
        java.util.logging.Handler capture = new java.util.logging.Handler() {
            @Override
            public void publish(java.util.logging.LogRecord r) {
                if (root.isLoggable(r.getLevel())) {
                    records.add(r);
                }
            }

            @Override
            public void flush() {
            }

            @Override
            public void close() {
            }
        };
        root.addHandler(capture);
        try {
            assertEquals(0, cnl("figures --no-arm --in " + sweep + " --out " + dir.resolve("f1")).code());
            assertTrue(records.stream().anyMatch(r -> r.getLevel() == java.util.logging.Level.INFO),
                    "the figures note what they skip");
            records.clear();
            assertEquals(0, cnl("figures --no-arm -q --in " + sweep + " --out " + dir.resolve("f2")).code());
            assertEquals(List.of(), records, "-q: no INFO line");
        } finally {
            root.removeHandler(capture);
        }
    }

    @Test
    void withoutOut_commandsWriteIntoCnlCommandInTheWorkingDirectory_neverIntoExperiments() throws Exception {
        List<String> command = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java")
                .toString(), "-cp", System.getProperty("java.class.path"), CnlCommand.class.getName(), "compare",
                "--joints", "2", "--episodes", "1", "--train", "30", "--exploit", "5", "--method", "nearest-neighbour",
                "-q"));
        Process p = new ProcessBuilder(command).directory(dir.toFile()).redirectErrorStream(true).start();
        String output = new String(p.getInputStream().readAllBytes(), java.nio.charset.StandardCharsets.UTF_8);
        assertEquals(0, p.waitFor(), output);
        assertEquals(2, Files.readAllLines(dir.resolve("cnl-compare").resolve("compare.csv")).size());
        assertFalse(Files.exists(dir.resolve("experiments")));
        for (String sub : List.of("sweep", "compare", "reproduce", "demo", "merge")) {
            String help = cnl(sub + " --help").out().replaceAll("\\s+", " ");
            assertTrue(help.contains("cnl-" + sub + " in the working directory"), help);
        }
    }
}
