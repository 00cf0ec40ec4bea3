package io.github.cnl.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.SeededRandom;
import io.github.cnl.persist.LearnerFile;
import io.github.cnl.tasks.Episode;
import io.github.cnl.tasks.Protocol;
import io.github.cnl.tasks.arm.ArmModel;
import io.github.cnl.tasks.arm.ArmModelFile;
import io.github.cnl.tasks.arm.ArmTask;
import io.github.cnl.tasks.table.CsvTables;
import io.github.cnl.tasks.table.DataTable;
import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/** {@code cnl learn} on a user's CSV, then {@code cnl predict --data --out} from the saved model. */
class LearnCommandTest {

    @TempDir
    static Path dir;

    private static Path train;
    private static Path query;
    private static Path model;
    private static String learnt;

    /** The two outputs of four inputs, f = x1 + 2 x2 − x3 x4 and g = sin(3 x1) + x4², and a decoy column. */
    private static String csv(int rows, long seed) {
        SeededRandom rng = new SeededRandom(seed);
        StringBuilder b = new StringBuilder("g,x4,id,x3,x2,x1,f\n");
        for (int i = 0; i < rows; i++) {
            double x1 = rng.nextDouble();
            double x2 = rng.nextDouble();
            double x3 = rng.nextDouble();
            double x4 = rng.nextDouble();
            double f = x1 + 2 * x2 - x3 * x4;
            double g = Math.sin(3 * x1) + x4 * x4;
            b.append(String.format(Locale.ROOT, "%.17g,%.17g,%d,%.17g,%.17g,%.17g,%.17g%n", g, x4, i, x3, x2, x1, f));
        }
        return b.toString();
    }

    private record Run(int code, String out, String err) {
    }

    private static Run cnl(String... args) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        CommandLine cl = CnlCommand.commandLine();
        cl.setOut(new PrintWriter(out, true));
        cl.setErr(new PrintWriter(err, true));
        int code = cl.execute(args);
        return new Run(code, out.toString(), err.toString());
    }

    private static Run learn(Path data, Path saveModel, String... more) {
        List<String> args = new java.util.ArrayList<>(List.of("learn", "--data", data.toString(), "--inputs",
                "x1,x2,x3,x4", "--outputs", "f,g", "--save-model", saveModel.toString()));
        args.addAll(List.of(more));
        return cnl(args.toArray(new String[0]));
    }

    @BeforeAll
    static void learnATable() throws IOException {
        train = Files.writeString(dir.resolve("train.csv"), csv(1200, 101));
        query = Files.writeString(dir.resolve("query.csv"), csv(200, 102));
        model = dir.resolve("model.json");
        Run r = learn(train, model, "--seed", "3");
        assertEquals(0, r.code(), r.err());
        learnt = r.out();
    }

    @Test
    void learn_savesOneModelFile_withTheTableTask_andPrintsOneLine() throws IOException {
        assertEquals(1, learnt.lines().count(), learnt);
        assertTrue(learnt.startsWith("learnt 1200 rows of " + train + " (4 inputs, 2 outputs, 1200 cycles): "), learnt);
        assertTrue(learnt.contains("training MAE f "), learnt);
        assertTrue(learnt.contains("(mean: "), learnt);
        LearnerFile.Contents contents = LearnerFile.readContents(model);
        assertEquals(Map.of("task", "table", "inputs", "x1,x2,x3,x4", "outputs", "f,g", "order", "shuffled"),
                contents.task());
        assertEquals(2, contents.learner().config().outputs());
        try (var files = Files.list(dir)) {
            assertEquals(List.of(), files.filter(p -> p.getFileName().toString().startsWith("model.json.")).toList(),
                    "no sidecar, no temporary");
        }
    }

    @Test
    void predict_writesTheInputsAndOneColumnPerOutput_farBelowPredictingTheMean() throws IOException {
        Path out = dir.resolve("predictions.csv");
        Run r = cnl("predict", "--model", model.toString(), "--data", query.toString(), "--out", out.toString());
        assertEquals(0, r.code(), r.err());
        assertTrue(r.err().isEmpty() || r.err().matches("cnl predict: \\d+ of 200 rows extrapolate [^\n]*\n"), r.err());
        DataTable predicted = CsvTables.read(out);
        DataTable truth = CsvTables.read(query);
        DataTable training = CsvTables.read(train);
        assertEquals(List.of("x1", "x2", "x3", "x4", "f", "g", "confidence", "inside_context", "inside_ranges"),
                predicted.columns());
        assertEquals(truth.rowCount(), predicted.rowCount());
        for (String output : List.of("f", "g")) {
            int t = truth.columnIndex(output);
            int p = predicted.columnIndex(output);
            double mean = 0;
            for (int i = 0; i < training.rowCount(); i++) {
                mean += training.value(i, training.columnIndex(output)) / training.rowCount();
            }
            double error = 0;
            double baseline = 0;
            for (int i = 0; i < truth.rowCount(); i++) {
                assertEquals(truth.value(i, truth.columnIndex("x3")), predicted.value(i, predicted.columnIndex("x3")),
                        "the inputs repeated exactly");
                error += Math.abs(predicted.value(i, p) - truth.value(i, t)) / truth.rowCount();
                baseline += Math.abs(mean - truth.value(i, t)) / truth.rowCount();
            }
            assertTrue(error < baseline / 2, output + ": MAE " + error + " vs the mean's " + baseline);
        }
    }

    @Test
    void learn_isReproducible_andTheSeedMatters() throws IOException {
        Path again = dir.resolve("again.json");
        assertEquals(0, learn(train, again, "--seed", "3").code());
        assertEquals(Files.readString(model), Files.readString(again), "the same seed, the same file");
        Path other = dir.resolve("other.json");
        assertEquals(0, learn(train, other, "--seed", "4").code());
        assertFalse(Files.readString(model).equals(Files.readString(other)));
        Path fileOrder = dir.resolve("file-order.json");
        assertEquals(0, learn(train, fileOrder, "--file-order", "--error-margin", "0.05,0.02").code());
        LearnerFile.Contents c = LearnerFile.readContents(fileOrder);
        assertEquals("file", c.task().get("order"));
        assertEquals(List.of(0.05, 0.02), java.util.Arrays.stream(c.learner().config().errorMargins()).boxed().toList());
    }

    /** One line on the error stream, exit code 2, and no file written. */
    private static void refused(Run r, Path notWritten, String expected) {
        assertEquals(2, r.code(), r.err());
        assertEquals(1, r.err().lines().count(), r.err());
        assertTrue(r.err().contains(expected), r.err());
        assertEquals("", r.out());
        assertFalse(Files.exists(notWritten), notWritten + " must not be written");
    }

    @Test
    void learn_badInput_isOneLineAndExitTwo_beforeAnyWork() throws IOException {
        Path m = dir.resolve("refused.json");
        Path empty = Files.writeString(dir.resolve("empty.csv"), "");
        refused(learn(empty, m), m, "cnl learn: " + empty + " is empty: a table needs a header line");
        Path noName = Files.writeString(dir.resolve("noname.csv"), "x1,,x3,x4,f,g\n1,2,3,4,5,6\n");
        refused(learn(noName, m), m, noName + " line 1: column 2 of the header has no name");
        Path missing = Files.writeString(dir.resolve("missing.csv"), "x1,x2,x3,f,g\n1,2,3,5,6\n");
        refused(learn(missing, m), m, missing + " has no column \"x4\" (an input); its columns are x1, x2, x3, f, g");
        Path text = Files.writeString(dir.resolve("text.csv"), "x1,x2,x3,x4,f,g\n1,2,3,4,5,6\n1,2,three,4,5,6\n");
        refused(learn(text, m), m, text + " line 3, column \"x3\": \"three\" is not a number");
        refused(learn(dir.resolve("none.csv"), m), m, "--data " + dir.resolve("none.csv") + " does not exist");
        refused(learn(train, m, "--error-margin", "1,2,3"), m, "--error-margin takes one value for all outputs or"
                + " one per output (2), got 3");
        refused(learn(train, m, "--precision", "2"), m, "--precision must be in (0, 1], got 2.0");
        refused(cnl("learn", "--data", train.toString(), "--inputs", "x1,f", "--outputs", "f", "--save-model",
                m.toString()), m, "column \"f\" is named both as an input and as an output");
        Path taken = Files.createDirectories(dir.resolve("taken.json"));
        Run r = learn(train, taken);
        assertEquals(2, r.code());
        assertTrue(r.err().contains("--save-model: output file " + taken + " is a directory"), r.err());
        assertEquals(1, r.err().lines().count(), r.err());
    }

    @Test
    void predict_badInput_isOneLineAndExitTwo_andWritesNoOutput() throws IOException {
        Path out = dir.resolve("refused.csv");
        Path noX4 = Files.writeString(dir.resolve("nox4.csv"), "x1,x2,x3\n1,2,3\n");
        refused(cnl("predict", "--model", model.toString(), "--data", noX4.toString(), "--out", out.toString()), out,
                noX4 + " has no column \"x4\" (an input); its columns are x1, x2, x3");
        Path text = Files.writeString(dir.resolve("qtext.csv"), "x4,x3,x2,x1\n1,2,3,x\n");
        refused(cnl("predict", "--model", model.toString(), "--data", text.toString(), "--out", out.toString()), out,
                text + " line 2, column \"x1\": \"x\" is not a number");
        Path empty = Files.writeString(dir.resolve("qempty.csv"), "\n\n");
        refused(cnl("predict", "--model", model.toString(), "--data", empty.toString(), "--out", out.toString()), out,
                empty + " is empty");
        Path none = dir.resolve("missing.json");
        refused(cnl("predict", "--model", none.toString(), "--data", query.toString(), "--out", out.toString()), out,
                "cnl predict: model file " + none + " does not exist");
        refused(cnl("predict", "--model", model.toString(), "--goal", "1,2"), out,
                model + " is a model of a table (inputs x1,x2,x3,x4, outputs f,g): give --data QUERY.csv --out"
                        + " PREDICTIONS.csv, not --goal");
        Path armModel = dir.resolve("arm.json");
        ArmTask arm = ArmTask.planar(2);
        ArmModelFile.write(armModel, new ArmModel(new Episode(LearnerConfig.builder().perceptions(3).build(), arm,
                Protocol.builder().learningCycles(50).build(), 1).learn().learner(), arm));
        refused(cnl("predict", "--model", armModel.toString(), "--data", query.toString(), "--out", out.toString()),
                out, armModel + " is a model of a planar arm of 2 joints: give --goal, not --data or --out");
        Path file = Files.writeString(dir.resolve("a-file"), "x");
        Path underFile = file.resolve("p.csv");
        refused(cnl("predict", "--model", model.toString(), "--data", query.toString(), "--out", underFile.toString()),
                underFile, "--out: output " + file + " exists and is not a directory");
        Path outDir = Files.createDirectories(dir.resolve("out-dir"));
        Run r = cnl("predict", "--model", model.toString(), "--data", query.toString(), "--out", outDir.toString());
        assertEquals(2, r.code());
        assertEquals("cnl predict: --out: output file " + outDir + " is a directory\n", r.err());
    }
}
