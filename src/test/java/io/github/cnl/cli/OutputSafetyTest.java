package io.github.cnl.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.experiment.DirectoryLock;
import io.github.cnl.experiment.PlanFile;
import io.github.cnl.experiment.StudyDirectory;
import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/**
 * Outputs that never escape: no command writes through a symbolic link, over one of its inputs,
 * into a directory made by another command or plan, or into a directory it had to invent; each
 * such output is refused with one line and exit code 2, before any work, leaving every file as it
 * was.
 */
class OutputSafetyTest {

    private static final String TINY = "--joints 2 --train 20 --exploit 5 --episodes 1 -q";

    @TempDir
    Path dir;

    private record Result(int code, String out, String err) {
        String line() {
            List<String> lines = err.lines().toList();
            assertEquals(1, lines.size(), "one line on stderr: " + err);
            return lines.get(0);
        }
    }

    private static Result cnl(String args) {
        return cnl(args.trim().split("\\s+"));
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

    private static void assertRefused(Result r, String word) {
        assertEquals(CnlCommand.USAGE, r.code(), r.err());
        assertTrue(r.line().contains(word), r.err());
    }

    private Path precious() throws IOException {
        return Files.writeString(dir.resolve("precious.txt"), "a user's file\n");
    }

    private static String read(Path file) throws IOException {
        return Files.readString(file);
    }

    private Path sweepDir(String name) {
        Path out = dir.resolve(name);
        Result r = cnl("sweep --out " + out + " " + TINY);
        assertEquals(0, r.code(), r.err());
        return out;
    }

    @Test
    void symlinkedLockFile_isNeverFollowed_andTheFileItNamesIsUntouched() throws IOException {
        Path precious = precious();
        Path out = Files.createDirectories(dir.resolve("sl"));
        Files.createSymbolicLink(out.resolve(DirectoryLock.NAME), precious);
        assertRefused(cnl("sweep --out " + out + " " + TINY), "symbolic link");
        assertEquals("a user's file\n", read(precious));
        assertFalse(Files.exists(out.resolve(PlanFile.NAME)));
    }

    @Test
    void hardLinkedLockFile_isRefused_andLeftUntouched() throws IOException {
        Path precious = precious();
        Path out = Files.createDirectories(dir.resolve("hl"));
        Files.createLink(out.resolve(DirectoryLock.NAME), precious);
        assertRefused(cnl("sweep --out " + out + " " + TINY), "not a cnl lock file");
        assertEquals("a user's file\n", read(precious));
    }

    @Test
    void danglingLinkAmongTheOutputs_isRefused_andNothingIsCreatedWhereItPoints() throws IOException {
        Path out = Files.createDirectories(dir.resolve("dangling"));
        Path elsewhere = dir.resolve("elsewhere.csv");
        Files.createSymbolicLink(out.resolve("episodes.csv"), elsewhere);
        assertRefused(cnl("sweep --out " + out + " " + TINY), "symbolic link");
        assertFalse(Files.exists(elsewhere));
        Files.delete(out.resolve("episodes.csv"));
        Files.createSymbolicLink(out.resolve(StudyDirectory.FIGURES), Files.createDirectories(dir.resolve("other")));
        assertRefused(cnl("sweep --out " + out + " " + TINY), "symbolic link");
    }

    @Test
    void linkedOutputFiles_ofLearnPredictAndRun_areRefused() throws IOException {
        Path precious = precious();
        Path data = Files.writeString(dir.resolve("train.csv"), table(50));
        Path link = dir.resolve("model.json");
        Files.createSymbolicLink(link, precious);
        assertRefused(cnl("learn", "--data", data.toString(), "--inputs", "x", "--outputs", "y", "--save-model",
                link.toString()), "symbolic link");
        assertEquals("a user's file\n", read(precious));
        Path models = Files.createDirectories(dir.resolve("models"));
        Files.createSymbolicLink(models.resolve("model-2j-e0.json"), precious);
        assertRefused(cnl("run --save-model " + models + " " + TINY), "symbolic link");
        assertEquals("a user's file\n", read(precious));
    }

    private static String table(int rows) {
        StringBuilder b = new StringBuilder("x,y\n");
        for (int i = 0; i < rows; i++) {
            double x = i / (double) rows;
            b.append(String.format(Locale.ROOT, "%.6f,%.6f%n", x, x * x));
        }
        return b.toString();
    }

    @Test
    void learnSavingOverItsData_isRefusedBeforeLearning_andTheDataKept() throws IOException {
        Path data = Files.writeString(dir.resolve("train.csv"), table(50));
        String before = read(data);
        assertRefused(cnl("learn", "--data", data.toString(), "--inputs", "x", "--outputs", "y", "--save-model",
                data.toString()), "is also --data");
        Files.createDirectories(dir.resolve("sub"));
        assertRefused(cnl("learn", "--data", data.toString(), "--inputs", "x", "--outputs", "y", "--save-model",
                dir.resolve("sub").resolve("..").resolve("train.csv").toString()), "is also --data");
        assertEquals(before, read(data));
    }

    @Test
    void predictWritingOverItsModelOrQuery_isRefused_andBothKept() throws IOException {
        Path data = Files.writeString(dir.resolve("train.csv"), table(50));
        Path model = dir.resolve("model.json");
        Result learnt = cnl("learn", "--data", data.toString(), "--inputs", "x", "--outputs", "y", "--save-model",
                model.toString());
        assertEquals(0, learnt.code(), learnt.err());
        String modelText = read(model);
        String query = read(data);
        assertRefused(cnl("predict", "--model", model.toString(), "--data", data.toString(), "--out",
                model.toString()), "is also --model");
        assertRefused(cnl("predict", "--model", model.toString(), "--data", data.toString(), "--out",
                data.toString()), "is also --data");
        assertEquals(modelText, read(model));
        assertEquals(query, read(data));
    }

    @Test
    void learnSavingToAFileAnotherRunIsSaving_isRefused() throws IOException {
        Path data = Files.writeString(dir.resolve("train.csv"), table(50));
        Path model = dir.resolve("model.json");
        try (DirectoryLock other = DirectoryLock.beside(model)) {
            assertRefused(cnl("learn", "--data", data.toString(), "--inputs", "x", "--outputs", "y", "--save-model",
                    model.toString()), "in use by another cnl run");
            assertFalse(Files.exists(model));
        }
        Result r = cnl("learn", "--data", data.toString(), "--inputs", "x", "--outputs", "y", "--save-model",
                model.toString());
        assertEquals(0, r.code(), r.err());
    }

    @Test
    void demoOverAnotherCommandsDirectory_isRefused_andItsRowsKept() throws IOException {
        Path sweep = sweepDir("sweep");
        String rows = read(sweep.resolve("episodes.csv"));
        String plan = read(sweep.resolve(PlanFile.NAME));
        assertRefused(cnl("demo --out " + sweep + " -q"), "another plan");
        assertEquals(rows, read(sweep.resolve("episodes.csv")));
        assertEquals(plan, read(sweep.resolve(PlanFile.NAME)));
        Path compare = dir.resolve("compare");
        Result c = cnl("compare --out " + compare + " --methods nearest-neighbour " + TINY);
        assertEquals(0, c.code(), c.err());
        assertRefused(cnl("demo --out " + compare + " -q"), "rows of a compare run");
        assertRefused(cnl("sweep --out " + compare + " " + TINY), "rows of a compare run");
    }

    @Test
    void sweepIntoANonEmptyDirectoryWithoutPlan_isRefused_andItsFilesKept() throws IOException {
        Path out = Files.createDirectories(dir.resolve("mine"));
        Path summary = Files.writeString(out.resolve("summary.csv"), "a user's summary\n");
        assertRefused(cnl("sweep --out " + out + " " + TINY), "not empty");
        assertRefused(cnl("demo --out " + out + " -q"), "not empty");
        assertRefused(cnl("compare --out " + out + " " + TINY), "not empty");
        assertEquals("a user's summary\n", read(summary));
        assertEquals(List.of("summary.csv"), names(out));
    }

    private static List<String> names(Path dir) throws IOException {
        try (Stream<Path> files = Files.list(dir)) {
            return files.map(p -> p.getFileName().toString()).sorted().toList();
        }
    }

    @Test
    void modelsOrFiguresIntoAStudysDirectory_areRefused() throws IOException {
        Path sweep = sweepDir("sweep");
        List<String> before = names(sweep);
        assertRefused(cnl("run --save-model " + sweep + " " + TINY), "holds the rows of a cnl sweep");
        assertRefused(cnl("figures --in " + sweep + " --out " + sweep + " --no-arm"), "holds the rows of a cnl sweep");
        assertEquals(before, names(sweep));
    }

    @Test
    void missingParents_areNeverCreated_andTheMessageNamesTheMissingOne() throws IOException {
        Path typo = dir.resolve("typo");
        assertRefused(cnl("sweep --out " + typo.resolve("dir") + " " + TINY), typo + " does not exist");
        Path data = Files.writeString(dir.resolve("train.csv"), table(50));
        assertRefused(cnl("learn", "--data", data.toString(), "--inputs", "x", "--outputs", "y", "--save-model",
                typo.resolve("model.json").toString()), typo + " does not exist");
        assertRefused(cnl("run --save-model " + typo.resolve("models") + " " + TINY), typo + " does not exist");
        assertFalse(Files.exists(typo));
        Result r = cnl("sweep --out " + dir.resolve("new") + " " + TINY);
        assertEquals(0, r.code(), r.err());
    }

    @Test
    void modelsOfTwoTasks_neverReplaceEachOther() throws IOException {
        Path models = dir.resolve("models");
        String tiny = "--joints 4 --train 20 --exploit 5 --episodes 1 -q";
        assertEquals(0, cnl("run --task spatial --save-model " + models + " " + tiny).code());
        assertEquals(0, cnl("run --save-model " + models + " " + tiny).code());
        List<String> files = new ArrayList<>(names(models));
        files.remove(DirectoryLock.NAME);
        assertEquals(List.of("model-4j-e0.json", "model-4j-spatial-e0.json"), files);
        assertTrue(cnl("predict --model " + models.resolve("model-4j-spatial-e0.json") + " --goal 1,1,1").out()
                .startsWith("goal (1.0, 1.0, 1.0)"));
    }

    @Test
    void mergeOfADirectoryARunningSweepHolds_isRefused() throws IOException {
        Path shard = sweepDir("shard");
        try (DirectoryLock running = DirectoryLock.acquire(shard)) {
            assertRefused(cnl("merge --out " + dir.resolve("merged") + " " + shard), "in use by another cnl run");
        }
        assertFalse(Files.exists(dir.resolve("merged").resolve("episodes.csv")));
        Result r = cnl("merge --out " + dir.resolve("merged") + " " + shard);
        assertEquals(0, r.code(), r.err());
        assertEquals(Arrays.asList(read(shard.resolve("episodes.csv"))),
                List.of(read(dir.resolve("merged").resolve("episodes.csv"))));
    }
}
