package io.github.cnl.experiment.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.experiment.EpisodeRow;
import io.github.cnl.experiment.EpisodesCsv;
import io.github.cnl.experiment.ExperienceRunner;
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
        "sweep",
        "run --joints 0",
        "run --joints 1",
        "run --precision 2",
        "run --goals disk",
        "run --joints two",
        "run --episodes 0",
        "run --bogus",
        "merge --out OUT",
        "merge --out OUT nowhere",
        "figures --in OUT",
        "figures",
        "demo --out OUT --threads 0",
        "reproduce --out OUT --threads 0",
        "reproduce --out OUT --shard 1/0",
        "nosuchcommand",
        "compare --joints 1,3",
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
        assertEquals("cnl sweep: joints must be >= 2, got 0 (see 'cnl sweep --help')", r.err().strip());
        Result list = cnl("sweep", "--out", out(), "--neighborhood", "0:16:x");
        assertEquals("cnl sweep: --neighborhood: malformed list '0:16:x': 'x' is not a decimal number"
                + " (see 'cnl sweep --help')", list.err().strip());
        Result unknown = cnl("run", "--jionts", "3");
        assertEquals("cnl run: Unknown options: '--jionts', '3' (see 'cnl run --help')", unknown.err().strip());
    }

    @Test
    void unwritableOut_refusedBeforeAnythingRuns() throws IOException {
        Path file = dir.resolve("file");
        Files.writeString(file, "x");
        for (Path bad : List.of(file, file.resolve("sub"))) {
            Result r = cnl("sweep", "--out", bad.toString(), "--joints", "2", "--train", "50", "--exploit", "20");
            assertEquals(CnlCommand.USAGE, r.code());
            assertEquals(1, r.errLines().size(), r.err());
        }
        assertEquals("x", Files.readString(file));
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
    void run_printsOneLinePerExperienceThenMeanAndStd() {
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
    void run_sameSeedsAsTheSweepOfThatCell() throws IOException {
        Result run = cnl("run --joints 2 --episodes 2 --seed 9 " + TINY);
        Result sweep = cnl("sweep --quiet --joints 2 --episodes 2 --seed 9 " + TINY + " --out " + out());
        assertEquals(0, sweep.code(), sweep.err());
        for (EpisodeRow row : EpisodesCsv.read(dir.resolve("out").resolve(EpisodesCsv.FILE_NAME)).rows()) {
            assertTrue(run.out().contains(Long.toString(row.seed())), run.out());
        }
    }

    @Test
    void sweep_writesBothFilesAndPrintsTheSummary() throws IOException {
        Result r = cnl("sweep --joints 2,3 --neighborhood 0,4 --episodes 2 --threads 2 " + TINY + " --out " + out());
        assertEquals(0, r.code(), r.err());
        assertEquals(List.of("running 8 of 8 experiences on 2 threads"), r.errLines());
        Path episodes = dir.resolve("out").resolve(EpisodesCsv.FILE_NAME);
        assertEquals(9, Files.readAllLines(episodes).size());
        assertEquals(SummaryCsv.HEADER, Files.readAllLines(dir.resolve("out").resolve(SummaryCsv.FILE_NAME)).get(0));
        assertTrue(r.out().contains("error %"), r.out());
        assertEquals(4 + 2 + 2, r.out().split("\\R").length, r.out());

        Result again = cnl("sweep --joints 3,2 --neighborhood 4,0 --episodes 2 " + TINY + " --out " + out());
        assertEquals(0, again.code(), again.err());
        assertEquals(List.of("running 0 of 8 experiences on 1 threads (8 already in " + out() + ")"),
                again.errLines());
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
        assertTrue(merge.out().contains("merged 4 rows from 2 files (0 duplicates dropped)"), merge.out());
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
        assertTrue(r.err().contains("conflicting rows"), r.err());
        assertFalse(Files.exists(dir.resolve("out")));
    }

    @Test
    void figures_unregisteredWithoutAWriter_callsTheWriterWithOne() throws IOException {
        CommandLine without = CnlCommand.commandLine(ExperienceRunner.learning(), Optional.empty());
        without.setErr(new PrintWriter(new StringWriter()));
        assertEquals(CnlCommand.USAGE, without.execute("figures", "--in", out()));
        List<Path[]> calls = new ArrayList<>();
        CommandLine cl = CnlCommand.commandLine(ExperienceRunner.learning(),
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
                "the first experience replayed from its seed and drawn");
        assertTrue(Files.isRegularFile(figures.resolve("arm-2-joints-e0-contexts-xy.png")));
    }

    private static List<String> outcomes(Path d) throws IOException {
        List<String> lines = new ArrayList<>();
        for (String line : Files.readAllLines(d.resolve(EpisodesCsv.FILE_NAME))) {
            lines.add(line.substring(0, nthComma(line, EpisodeRow.COLUMNS.size() - EpisodeRow.TIME_COLUMNS)));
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
}
