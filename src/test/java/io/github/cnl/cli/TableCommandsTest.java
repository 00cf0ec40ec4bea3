package io.github.cnl.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.AnswerMode;
import io.github.cnl.core.Exploitation;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.SeededRandom;
import io.github.cnl.persist.LearnerFile;
import io.github.cnl.tasks.table.CsvTables;
import io.github.cnl.tasks.table.CsvText;
import io.github.cnl.tasks.table.DataTable;
import io.github.cnl.tasks.table.ScoreReport;
import io.github.cnl.tasks.table.TableColumns;
import io.github.cnl.tasks.table.TableModel;
import io.github.cnl.tasks.table.TableModelFile;
import io.github.cnl.tasks.table.TableSettings;
import io.github.cnl.tasks.table.TableTask;
import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringReader;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/**
 * The table commands beyond a plain learn and predict: {@code score}, {@code learn --keep-rows},
 * {@code --test-fraction}, {@code --model} (continue training), and the CSV habits (text columns,
 * {@code --keep}, {@code --out -}, {@code --delimiter}, progress and {@code --quiet}).
 */
class TableCommandsTest {

    @TempDir
    static Path dir;

    private static Path train;
    private static Path more;
    private static Path test;
    private static Path kept;
    private static Path bare;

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

    /** y = x1 − 2 x2 + x1 x2 and z = cos(2 x1), with a text column "name" and a numeric "id". */
    private static String csv(int rows, long seed, char d) {
        SeededRandom rng = new SeededRandom(seed);
        StringBuilder b = new StringBuilder(String.join(String.valueOf(d), "name", "x1", "id", "x2", "y", "z"))
                .append('\n');
        for (int i = 0; i < rows; i++) {
            double x1 = rng.nextDouble();
            double x2 = rng.nextDouble();
            String name = i % 7 == 0 ? "\"row " + i + ", \"\"odd\"\"\"" : "row-" + i;
            b.append(String.join(String.valueOf(d), name, num(x1), Integer.toString(i), num(x2),
                    num(x1 - 2 * x2 + x1 * x2), num(Math.cos(2 * x1)))).append('\n');
        }
        return b.toString();
    }

    private static String num(double v) {
        return String.format(Locale.ROOT, "%.17g", v);
    }

    private static List<String> learnArgs(Path data, Path save, String... more) {
        List<String> args = new ArrayList<>(List.of("learn", "--data", data.toString(), "--inputs", "x1,x2",
                "--outputs", "y,z", "--save-model", save.toString()));
        args.addAll(List.of(more));
        if (!args.contains("--seed")) {
            args.addAll(List.of("--seed", "5"));
        }
        return args;
    }

    private static Run learn(Path data, Path save, String... more) {
        return cnl(learnArgs(data, save, more).toArray(new String[0]));
    }

    /** The learner file of a model's learner alone, to compare learners to the bit. */
    private static String learnerText(Path model) throws IOException {
        return learnerText(TableModelFile.read(model));
    }

    private static String learnerText(TableModel model) throws IOException {
        Path file = Files.createTempFile(dir, "learner", ".json");
        LearnerFile.write(model.learner().exportState(), file);
        return Files.readString(file);
    }

    @BeforeAll
    static void tables() throws IOException {
        train = Files.writeString(dir.resolve("train.csv"), csv(600, 1, ','));
        more = Files.writeString(dir.resolve("more.csv"), csv(300, 2, ','));
        test = Files.writeString(dir.resolve("test.csv"), csv(200, 3, ','));
        kept = dir.resolve("kept.json");
        Run r = learn(train, kept, "--keep-rows");
        assertEquals(0, r.code(), r.err());
        bare = dir.resolve("bare.json");
        assertEquals(0, learn(train, bare).code());
    }

    @Test
    void learn_readsATableWithTextInItsUnusedColumns() {
        Run r = learn(train, dir.resolve("text.json"));
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().startsWith("learnt 600 rows of " + train), r.out());
    }

    @Test
    void keepRows_savesTheRowsLearnt_andOnlyWhenAsked() throws IOException {
        TableModel withRows = TableModelFile.read(kept);
        DataTable rows = withRows.trainingRows().orElseThrow();
        assertEquals(List.of("x1", "x2", "y", "z"), rows.columns());
        DataTable file = new CsvText[] {CsvText.read(train, ',')}[0].numbers(List.of("x1", "x2", "y", "z"));
        assertEquals(file.rowCount(), rows.rowCount());
        for (int i = 0; i < rows.rowCount(); i++) {
            assertArrayEquals(file.row(i), rows.row(i), "row " + i + " in the file's order, to the bit");
        }
        assertEquals(List.of(TableModelFile.TRAINING_ROWS), List.copyOf(LearnerFile.readContents(kept).tables().keySet()));
        assertTrue(LearnerFile.readContents(bare).tables().isEmpty(), "no rows without --keep-rows");
        assertEquals(learnerText(bare), learnerText(kept), "keeping the rows changes nothing in the learner");
    }

    private static final Pattern SCORE_LINE = Pattern.compile("\\s*(\\S+)\\s+(cnl|training mean|1-NN)\\s+(\\S+)\\s+(\\S+)"
            + "\\s+(\\S+)");

    /** The numbers of the score table: output and predictor, then RMSE, MAE and R². */
    private static List<String[]> scoreLines(String text) {
        List<String[]> lines = new ArrayList<>();
        for (String line : text.lines().toList()) {
            Matcher m = SCORE_LINE.matcher(line);
            if (m.matches()) {
                lines.add(new String[] {m.group(1), m.group(2), m.group(3), m.group(4), m.group(5)});
            }
        }
        return lines;
    }

    @Test
    void score_printsEachOutputsErrors_besideTheBaselines_theSameNumbersAsJava() throws IOException {
        Run r = cnl("score", "--model", kept.toString(), "--data", test.toString());
        assertEquals(0, r.code(), r.err());
        assertEquals("", r.err());
        List<String[]> lines = scoreLines(r.out());
        assertEquals(6, lines.size(), r.out());
        ScoreReport java = TableModelFile.read(kept).score(CsvText.read(test, ',').numbers(List.of("x1", "x2", "y",
                "z")));
        for (int k = 0; k < 2; k++) {
            String[] model = lines.get(3 * k);
            String[] mean = lines.get(3 * k + 1);
            String[] nearest = lines.get(3 * k + 2);
            assertEquals(List.of(k == 0 ? "y" : "z", "cnl"), List.of(model[0], model[1]));
            assertEquals("training mean", mean[1]);
            assertEquals("1-NN", nearest[1]);
            assertEquals(String.format(Locale.ROOT, "%.6g", java.model().rootMeanSquareError()[k]), model[2]);
            assertEquals(String.format(Locale.ROOT, "%.6g", java.model().meanAbsoluteError()[k]), model[3]);
            assertEquals(String.format(Locale.ROOT, "%.4f", java.model().rSquared()[k]), model[4]);
            assertEquals(String.format(Locale.ROOT, "%.6g", java.nearestNeighbor().get().rootMeanSquareError()[k]),
                    nearest[2]);
            assertTrue(Double.parseDouble(model[2]) < Double.parseDouble(mean[2]) / 2, r.out());
            assertTrue(Math.abs(Double.parseDouble(mean[4])) < 0.1, "the mean's R2 is near 0: " + r.out());
        }
        assertTrue(r.out().contains("baselines from the 600 training rows the model keeps"), r.out());
    }

    @Test
    void score_withoutTrainingRows_saysSo_andScoresTheModelAlone() {
        Run r = cnl("score", "--model", bare.toString(), "--data", test.toString());
        assertEquals(0, r.code(), r.err());
        assertEquals(2, scoreLines(r.out()).size(), r.out());
        assertTrue(r.out().contains("no baselines: " + bare + " holds no training rows"), r.out());
        assertTrue(r.out().contains("--keep-rows"), r.out());
    }

    @Test
    void testFraction_learnsTheOtherRows_andPrintsTheHeldOutScores_seeded() throws IOException {
        Path m = dir.resolve("held.json");
        Run r = learn(train, m, "--test-fraction", "0.25", "--keep-rows");
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().startsWith("learnt 450 rows of " + train + " (150 more held out)"), r.out());
        assertTrue(r.out().contains("scores on the 150 rows held out:"), r.out());
        assertEquals(6, scoreLines(r.out()).size(), r.out());
        DataTable learnt = TableModelFile.read(m).trainingRows().orElseThrow();
        assertEquals(450, learnt.rowCount());
        Path again = dir.resolve("held-again.json");
        Run same = learn(train, again, "--test-fraction", "0.25", "--keep-rows");
        assertEquals(r.out().replace(m.toString(), "M"), same.out().replace(again.toString(), "M"));
        assertEquals(Files.readString(m), Files.readString(again), "the same seed holds out the same rows");
        Path other = dir.resolve("held-other.json");
        assertEquals(0, learn(train, other, "--test-fraction", "0.25", "--keep-rows", "--seed", "6").code());
        assertFalse(Arrays.deepEquals(learnt.rows().toArray(), TableModelFile.read(other).trainingRows().orElseThrow()
                .rows().toArray()), "another seed holds out other rows");
        // the scores printed are those of the saved model on the rows held out
        DataTable all = CsvText.read(train, ',').numbers(List.of("x1", "x2", "y", "z"));
        List<double[]> held = new ArrayList<>();
        for (double[] row : all.rows()) {
            boolean in = false;
            for (double[] l : learnt.rows()) {
                in |= Arrays.equals(l, row);
            }
            if (!in) {
                held.add(row);
            }
        }
        assertEquals(150, held.size());
        ScoreReport java = TableModelFile.read(m).score(DataTable.of("held", all.columns(), held));
        assertEquals(String.format(Locale.ROOT, "%.6g", java.model().rootMeanSquareError()[1]),
                scoreLines(r.out()).get(3)[2]);
    }

    @Test
    void continueTraining_startsFromTheSavedModel_andAddsItsRows() throws IOException {
        Path m2 = dir.resolve("continued.json");
        Run r = cnl("learn", "--model", kept.toString(), "--data", more.toString(), "--save-model", m2.toString(),
                "--seed", "7");
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().contains("(continued from " + kept + ")"), r.out());
        TableModel before = TableModelFile.read(kept);
        TableModel after = TableModelFile.read(m2);
        assertEquals(900, after.trainingRows().orElseThrow().rowCount(), "the kept rows, then the new ones");
        assertEquals(before.learner().config(), after.learner().config(), "the learner keeps its options");
        assertEquals(before.learner().statistics().learningCycles() + 300, after.learner().statistics().learningCycles());
        // the same as learning the new rows into the loaded learner in Java
        TableModel again = TableModelFile.read(kept);
        io.github.cnl.tasks.table.TableTask task = io.github.cnl.tasks.table.TableTask.of(again.columns(),
                CsvText.read(more, ',').numbers(List.of("x1", "x2", "y", "z")));
        TableTraining.learn(io.github.cnl.tasks.TaskLearner.of(again.learner()), task, 1, 7,
                new LearningProgress(new PrintWriter(new StringWriter()), true, System::nanoTime, "t"));
        assertEquals(learnerText(again), learnerText(after));
        String before2 = Files.readString(kept);
        Run over = cnl("learn", "--model", kept.toString(), "--data", more.toString(), "--save-model", kept.toString());
        assertEquals(2, over.code());
        assertTrue(over.err().contains("--save-model " + kept + " is also --model"), over.err());
        assertEquals(before2, Files.readString(kept), "the model continued is not written over");
        Path noRows = dir.resolve("continued-bare.json");
        assertEquals(0, cnl("learn", "--model", bare.toString(), "--data", more.toString(), "--save-model",
                noRows.toString()).code());
        assertTrue(TableModelFile.read(noRows).trainingRows().isEmpty());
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
    void badInput_isOneLineAndExitTwo_andWritesNothing() throws IOException {
        Path m = dir.resolve("refused.json");
        refused(learn(train, m, "--test-fraction", "1"), m, "--test-fraction must be in (0, 1), got 1.0");
        refused(learn(train, m, "--test-fraction", "0.0001"), m, "--test-fraction 1.0E-4 of 600 rows holds out 0 rows");
        refused(cnl("learn", "--data", train.toString(), "--save-model", m.toString()), m,
                "give --inputs and --outputs (the columns to learn), or --model");
        refused(cnl("learn", "--model", kept.toString(), "--data", more.toString(), "--save-model", m.toString(),
                "--precision", "0.1"), m, "--precision cannot change the learner of --model " + kept);
        refused(cnl("learn", "--model", kept.toString(), "--data", more.toString(), "--save-model", m.toString(),
                "--outputs", "z,y"), m, "--model " + kept + " learnt inputs x1,x2 and outputs y,z");
        refused(cnl("learn", "--model", bare.toString(), "--data", more.toString(), "--save-model", m.toString(),
                "--keep-rows"), m, "--keep-rows: --model " + bare + " holds no training rows");
        refused(cnl("learn", "--model", dir.resolve("none.json").toString(), "--data", more.toString(), "--save-model",
                m.toString()), m, "--model " + dir.resolve("none.json") + " does not exist");
        refused(learn(train, m, "--delimiter", "x"), m, "--delimiter must be ',', ';', 'tab' or '|', got 'x'");
        Path semicolons = Files.writeString(dir.resolve("semi.csv"), csv(20, 4, ';'));
        refused(learn(semicolons, m), m, "(are the cells separated by ';'?)");
        Path decimalComma = Files.writeString(dir.resolve("comma.csv"), "x1;x2;y;z\n0,5;1;2;3\n");
        refused(learn(decimalComma, m, "--delimiter", ";"), m, "\"0,5\" is not a number (write a decimal point");
        Path open = Files.writeString(dir.resolve("open.csv"), "x1,x2,y,z\n\"1,2,3,4\n");
        refused(learn(open, m), m, open + " line 2: the quote opened in cell 1 is not closed");
        Path out = dir.resolve("refused.csv");
        refused(cnl("score", "--model", kept.toString(), "--data", dir.resolve("none.csv").toString()), out,
                "--data " + dir.resolve("none.csv") + " does not exist");
        Path noZ = Files.writeString(dir.resolve("noz.csv"), "x1,x2,y\n1,2,3\n");
        refused(cnl("score", "--model", kept.toString(), "--data", noZ.toString()), out,
                noZ + " has no column \"z\" (an output); its columns are x1, x2, y");
        refused(cnl("score", "--model", train.toString(), "--data", test.toString()), out, "cnl score: " + train);
        refused(cnl("predict", "--model", kept.toString(), "--data", test.toString(), "--out", out.toString(),
                "--keep", "y"), out, "--keep y: \"y\" is an output");
        refused(cnl("predict", "--model", kept.toString(), "--data", test.toString(), "--out", out.toString(),
                "--keep", "nope"), out, "--keep nope: " + test + " has no column \"nope\"");
        refused(cnl("predict", "--model", kept.toString(), "--data", test.toString(), "--out", out.toString(),
                "--keep", "id,id"), out, "--keep names \"id\" twice");
    }

    @Test
    void predict_keepsColumns_writesToStandardOutput_withTheQuerysDelimiter() throws IOException {
        Path tabs = Files.writeString(dir.resolve("tabs.tsv"), csv(30, 5, '\t'));
        Run r = cnl("predict", "--model", kept.toString(), "--data", tabs.toString(), "--out", "-", "--keep",
                "name,id", "--delimiter", "tab");
        assertEquals(0, r.code(), r.err());
        assertTrue(r.err().contains("cnl predict: predicted 30 rows of " + tabs + " (2 outputs: y, z, answer pooled): -\n"),
                r.err());
        CsvText written = CsvText.read(new StringReader(r.out()), "out", '\t');
        assertEquals(List.of("name", "id", "x1", "x2", "y", "z", "confidence", "inside_context", "inside_ranges"),
                written.columns());
        CsvText query = CsvText.read(tabs, '\t');
        Path file = dir.resolve("tabs-predicted.tsv");
        assertEquals(0, cnl("predict", "--model", kept.toString(), "--data", tabs.toString(), "--out", file.toString(),
                "--keep", "name,id", "--delimiter", "tab").code());
        assertEquals(r.out(), Files.readString(file), "the same text to a file or to standard output");
        TableModel model = TableModelFile.read(kept);
        for (int i = 0; i < 30; i++) {
            assertEquals(query.cell(i, query.columnIndex("name")), written.cell(i, 0), "text kept as it was");
            assertEquals(query.cell(i, query.columnIndex("id")), written.cell(i, 1));
            double[] x = {Double.parseDouble(query.cell(i, 1)), Double.parseDouble(query.cell(i, 3))};
            double[] predicted = model.predict(x);
            assertEquals(predicted[0], Double.parseDouble(written.cell(i, 4)));
            assertEquals(predicted[1], Double.parseDouble(written.cell(i, 5)));
        }
        assertTrue(r.out().contains("\"row 0, \"\"odd\"\"\""), "quoted again as it must be");
    }

    @Test
    void learn_isTheSameWhateverTheDelimiter() throws IOException {
        Path semicolons = Files.writeString(dir.resolve("train-semi.csv"), csv(600, 1, ';'));
        Path m = dir.resolve("semi.json");
        assertEquals(0, learn(semicolons, m, "--delimiter", ";", "--keep-rows").code());
        assertEquals(learnerText(kept), learnerText(m));
    }

    @Test
    void progress_isWrittenOnLongRunsOnly_andNeverWhenQuiet() {
        long[] now = {0};
        StringWriter text = new StringWriter();
        LearningProgress p = new LearningProgress(new PrintWriter(text), false, () -> now[0], "cnl learn");
        p.start(1024);
        for (int i = 0; i < 1024; i++) {
            now[0] += 10_000_000L; // 10 ms a cycle: 10 s in all
            p.cycle();
        }
        p.finish();
        List<String> lines = text.toString().lines().toList();
        assertEquals(List.of("cnl learn: 512/1024 cycles (50%), 0:05 spent, ~0:05 left",
                "cnl learn: 1024/1024 cycles (100%), 0:10 spent"), lines);
        StringWriter quiet = new StringWriter();
        LearningProgress q = new LearningProgress(new PrintWriter(quiet), true, () -> now[0], "cnl learn");
        q.start(1024);
        for (int i = 0; i < 1024; i++) {
            now[0] += 10_000_000L;
            q.cycle();
        }
        q.finish();
        assertEquals("", quiet.toString());
        StringWriter shortRun = new StringWriter();
        LearningProgress s = new LearningProgress(new PrintWriter(shortRun), false, () -> now[0], "cnl learn");
        s.start(1024);
        for (int i = 0; i < 1024; i++) {
            now[0] += 1_000_000L;
            s.cycle();
        }
        s.finish();
        assertEquals("", shortRun.toString(), "a run under 5 s prints nothing");
        assertEquals("", learn(train, dir.resolve("quiet.json"), "--quiet").err());
    }

    @Test
    void learn_takesTheScalesFromTheFile_andItsOptionsReplaceTheTableDefaults() throws IOException {
        LearnerConfig config = TableModelFile.read(bare).learner().config();
        DataTable rows = TableModelFile.read(kept).trainingRows().orElseThrow();
        TableTask task = TableTask.of(TableColumns.parse("x1,x2", "y,z"), rows);
        LearnerConfig expected = TableSettings.defaults().config(task, config.seed());
        assertEquals(expected, config, "the defaults, the file's ranges");
        assertEquals(TableSettings.DEFAULT_ANSWER, config.answer());
        Path m = dir.resolve("options.json");
        assertEquals(0, learn(train, m, "--precision", "0.2", "--neighborhood", "2", "--margin-fraction", "0.05",
                "--answer", "paper", "--passes", "2").code());
        LearnerConfig given = TableModelFile.read(m).learner().config();
        assertEquals(new TableSettings(0.2, 2, 0.05, 2, AnswerMode.PAPER).config(task, given.seed()), given);
        assertEquals(1200, TableModelFile.read(m).learner().statistics().learningCycles(), "two passes");
        Files.delete(m);
        refused(learn(train, m, "--error-margin", "0.1", "--margin-fraction", "0.1"), m,
                "give --error-margin or --margin-fraction, not both");
        refused(learn(train, m, "--margin-fraction", "2"), m, "--margin-fraction must be in (0, 1], got 2.0");
        refused(learn(train, m, "--passes", "1001"), m, "--passes must be in [1, 1000], got 1001");
        refused(learn(train, m, "--answer", "best"), m, "--answer");
        Path constant = Files.writeString(dir.resolve("constant.csv"), "x1,x2,y,z\n1,0,1,2\n1,1,3,4\n1,2,5,7\n");
        Run r = learn(constant, dir.resolve("constant.json"));
        assertEquals(0, r.code(), r.err());
        assertTrue(r.err().contains("cnl learn: input column x1 is constant"), r.err());
    }

    @Test
    void predict_writesEachAnswersConfidenceAndWhereItLies_andCountsTheExtrapolations() throws IOException {
        Path query = Files.writeString(dir.resolve("far.csv"), "x1,x2\n0.5,0.5\n3,0.5\n0.25,-2\n");
        TableModel model = TableModelFile.read(kept);
        for (AnswerMode mode : AnswerMode.values()) {
            Run r = cnl("predict", "--model", kept.toString(), "--data", query.toString(), "--out", "-", "--answer",
                    mode.name().toLowerCase(Locale.ROOT));
            assertEquals(0, r.code(), r.err());
            DataTable out = CsvTables.read(new StringReader(r.out()), "out");
            assertTrue(r.err().startsWith("cnl predict: 2 of 3 rows extrapolate (outside every context: 2, outside"
                    + " the ranges learnt: 2)\n"), r.err());
            for (int i = 0; i < 3; i++) {
                Exploitation e = model.learner().exploitFull(new double[] {out.value(i, 0), out.value(i, 1)}, mode);
                assertArrayEquals(e.predictions(), new double[] {out.value(i, 2), out.value(i, 3)});
                assertEquals(e.confidence(), out.value(i, 4));
                assertEquals(e.insideContext() ? 1 : 0, out.value(i, 5));
                assertEquals(e.insideRanges() ? 1 : 0, out.value(i, 6));
            }
            assertEquals(0, out.value(1, 6), "x1 = 3 lies outside the ranges learnt");
        }
        Run paper = cnl("score", "--model", kept.toString(), "--data", test.toString(), "--answer", "paper");
        Run pooled = cnl("score", "--model", kept.toString(), "--data", test.toString());
        assertTrue(paper.out().startsWith("scored " + kept + " (answer paper)"), paper.out());
        assertTrue(pooled.out().startsWith("scored " + kept + " (answer pooled)"), pooled.out());
        ScoreReport java = model.score(CsvText.read(test, ',').numbers(List.of("x1", "x2", "y", "z")), AnswerMode.PAPER);
        assertEquals(String.format(Locale.ROOT, "%.6g", java.model().rootMeanSquareError()[0]),
                scoreLines(paper.out()).get(0)[2]);
        refused(cnl("predict", "--model", dir.resolve("none.json").toString(), "--data", query.toString(), "--out",
                "-", "--answer", "any"), dir.resolve("none"), "--answer");
    }

    @Test
    void answerColumns_takeAPrefix_whenAColumnHasTheirName() throws IOException {
        Path named = Files.writeString(dir.resolve("named.csv"), "x1,x2,confidence\n0.5,0.5,high\n");
        Run r = cnl("predict", "--model", kept.toString(), "--data", named.toString(), "--out", "-", "--keep",
                "confidence");
        assertEquals(0, r.code(), r.err());
        assertEquals(List.of("confidence", "x1", "x2", "y", "z", "cnl_confidence", "inside_context", "inside_ranges"),
                CsvText.read(new StringReader(r.out()), "out", ',').columns());
    }

    private static final Pattern TUNE_LINE = Pattern.compile("tune: precision (\\S+), margin-fraction (\\S+),"
            + " neighborhood (\\S+), passes (\\d+), answer (paper|pooled): held-out error (\\S+)");

    @Test
    void tune_printsEverySettingTried_keepsTheBest_andLearnsItOnAllRows_whateverTheThreads() throws IOException {
        Path small = Files.writeString(dir.resolve("small.csv"), csv(60, 8, ','));
        Path m1 = dir.resolve("tuned1.json");
        Path m2 = dir.resolve("tuned2.json");
        Run one = cnl(learnArgs(small, m1, "--tune", "--tune-seconds", "0", "--threads", "1").toArray(new String[0]));
        Run two = cnl(learnArgs(small, m2, "--tune", "--tune-seconds", "0", "--threads", "2").toArray(new String[0]));
        assertEquals(0, one.code(), one.err());
        assertEquals(one.out().replace(m1.toString(), "M"), two.out().replace(m2.toString(), "M"));
        assertEquals(learnerText(m1), learnerText(m2), "the same model whatever the thread count");
        List<Matcher> tried = new ArrayList<>();
        for (String line : one.out().lines().toList()) {
            Matcher m = TUNE_LINE.matcher(line);
            if (m.matches()) {
                tried.add(m);
            }
        }
        int planned = TableTuning.grid().size();
        assertEquals(planned * TableTuning.PASSES.size() * AnswerMode.values().length, tried.size(), one.out());
        Matcher best = tried.get(0);
        for (Matcher m : tried) {
            if (Double.parseDouble(m.group(6)) < Double.parseDouble(best.group(6))) {
                best = m;
            }
        }
        String expected = "tune: best precision " + best.group(1) + ", margin-fraction " + best.group(2)
                + ", neighborhood " + best.group(3) + ", passes " + best.group(4) + ", answer " + best.group(5) + ", of "
                + tried.size() + " settings (" + planned + " of " + planned + " trainings); learnt again on all 60 rows";
        assertTrue(one.out().contains(expected + "\n"), one.out());
        TableModel tuned = TableModelFile.read(m1);
        TableSettings settings = new TableSettings(Double.parseDouble(best.group(1)), Double.parseDouble(best.group(3)),
                Double.parseDouble(best.group(2)), Integer.parseInt(best.group(4)),
                AnswerMode.valueOf(best.group(5).toUpperCase(Locale.ROOT)));
        TableTask all = TableTask.of(TableColumns.parse("x1,x2", "y,z"), CsvText.read(small, ',')
                .numbers(List.of("x1", "x2", "y", "z")));
        assertEquals(settings.config(all, tuned.learner().config().seed()), tuned.learner().config());
        assertEquals(60L * settings.passes(), tuned.learner().statistics().learningCycles());
    }

    @Test
    void tune_underABudget_triesTheFirstSettingAtLeast_andSaysSo() {
        Path m = dir.resolve("budget.json");
        Run r = cnl(learnArgs(train, m, "--tune", "--tune-seconds", "0.000001", "--threads", "1").toArray(new String[0]));
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().contains("(1 of " + TableTuning.grid().size() + " trainings, the others beyond"
                + " --tune-seconds)"), r.out());
    }

    @Test
    void tune_refusesWhatItChooses_andAContinuedModel() {
        Path m = dir.resolve("tune-refused.json");
        for (String option : List.of("--precision", "--neighborhood", "--margin-fraction", "--passes")) {
            refused(learn(train, m, "--tune", option, "1"), m, option + " cannot be given with --tune, which chooses it");
        }
        refused(learn(train, m, "--tune", "--answer", "paper"), m, "--answer cannot be given with --tune");
        refused(learn(train, m, "--tune", "--tune-seconds", "-1"), m, "--tune-seconds must be >= 0 (0: no limit), got -1.0");
        refused(learn(train, m, "--tune", "--threads", "0"), m, "--threads must be >= 1, got 0");
        refused(cnl("learn", "--model", kept.toString(), "--data", more.toString(), "--save-model", m.toString(), "--tune"),
                m, "--tune learns a new model; it cannot continue --model " + kept);
        Path four = dir.resolve("four.csv");
        try {
            Files.writeString(four, csv(4, 9, ','));
        } catch (IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
        refused(learn(four, m, "--tune"), m, "--tune needs at least 5 rows to learn, got 4");
    }
}
