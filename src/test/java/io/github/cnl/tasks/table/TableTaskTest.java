package io.github.cnl.tasks.table;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.ContextLearner;
import io.github.cnl.core.Exploitation;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.SeededRandom;
import io.github.cnl.tasks.Answer;
import io.github.cnl.tasks.Episode;
import io.github.cnl.tasks.EpisodeOutcome;
import io.github.cnl.tasks.EpisodeTrace;
import io.github.cnl.tasks.Protocol;
import io.github.cnl.tasks.Query;
import io.github.cnl.tasks.TaskDescription;
import io.github.cnl.tasks.TaskLearner;
import io.github.cnl.tasks.VectorSource;
import java.io.IOException;
import java.io.StringReader;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import org.junit.jupiter.api.Test;

class TableTaskTest {

    private static final TableColumns COLUMNS = TableColumns.parse("x1,x2,x3,x4", "f,g");

    /** A two-output function of four inputs, written as a user's CSV: a sorted column and a decoy first. */
    private static String csv(int rows, long seed) {
        SeededRandom rng = new SeededRandom(seed);
        StringBuilder b = new StringBuilder("id,g,x4,x3,x2,x1,f\n");
        for (int i = 0; i < rows; i++) {
            double x1 = rng.nextDouble();
            double x2 = rng.nextDouble();
            double x3 = rng.nextDouble();
            double x4 = (double) i / rows;
            double f = x1 + 2 * x2 - x3 * x4;
            double g = Math.sin(3 * x1) + x4 * x4;
            b.append(String.format(Locale.ROOT, "%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g%n", i, g, x4, x3, x2, x1, f));
        }
        return b.toString();
    }

    private static DataTable table(int rows, long seed) throws IOException {
        return CsvTables.read(new StringReader(csv(rows, seed)), "table-" + seed + ".csv");
    }

    @Test
    void twoOutputsOfFourInputs_predictedFarBelowTheTrainingMean() throws IOException {
        TableTask task = TableTask.of(COLUMNS, table(2000, 1)).withQueries(table(400, 2));
        LearnerConfig config = LearnerConfig.builder().perceptions(4).errorMargin(0.1).precisionRange(0.1).build();
        TaskLearner learner = new Episode(config, task, Protocol.builder().learningCycles(2000).build(), 7).learn();
        TableScore score = task.evaluate(learner::predict);
        assertEquals(List.of("f", "g"), score.outputs());
        assertEquals(400, score.rows());
        for (int k = 0; k < 2; k++) {
            double mae = score.meanAbsoluteError()[k];
            double base = score.baselineMeanAbsoluteError()[k];
            assertTrue(mae < base / 2, "output " + k + ": MAE " + mae + " vs the mean's " + base);
            assertTrue(score.rootMeanSquareError()[k] < score.baselineRootMeanSquareError()[k] / 2, score.toString());
            assertTrue(score.rootMeanSquareError()[k] >= mae);
        }
    }

    @Test
    void oneLearnerOfTwoOutputs_exploitsAHeldOutSubset_farBelowTheTrainingMean() throws IOException {
        DataTable all = table(1500, 8);
        List<double[]> trainRows = new ArrayList<>();
        List<double[]> heldRows = new ArrayList<>();
        for (int i = 0; i < all.rowCount(); i++) {
            (i % 5 == 0 ? heldRows : trainRows).add(all.row(i));
        }
        DataTable train = DataTable.of("train", all.columns(), trainRows);
        DataTable held = DataTable.of("held", all.columns(), heldRows);
        TableTask task = TableTask.of(COLUMNS, train).withQueries(held);
        LearnerConfig config = LearnerConfig.builder().perceptions(4).outputs(2).errorMargins(0.05, 0.03).build();
        Protocol protocol = Protocol.builder().learningCycles(train.rowCount()).exploitationCycles(held.rowCount())
                .build();
        EpisodeTrace t = new Episode(config, task, protocol, 9).trace();
        ContextLearner learner = t.learner().learner();
        assertEquals(2, learner.outputs(), "one learner of both outputs");
        assertEquals(train.rowCount(), t.outcome().learner().learningCycles());
        double[] means = task.trainingMeans();
        double[] error = new double[2];
        double[] baseline = new double[2];
        for (int g = 0; g < t.goals().size(); g++) {
            double[] goal = t.goals().get(g);
            double[] inputs = Arrays.copyOf(goal, 4);
            Exploitation e = learner.exploit(new int[] {0, 1, 2, 3}, inputs);
            assertArrayEquals(e.predictions(), t.answers().get(g).outputs(), "both outputs from one context");
            for (int k = 0; k < 2; k++) {
                error[k] += Math.abs(e.prediction(k) - goal[4 + k]) / t.goals().size();
                baseline[k] += Math.abs(means[k] - goal[4 + k]) / t.goals().size();
            }
        }
        for (int k = 0; k < 2; k++) {
            assertTrue(error[k] < baseline[k] / 2, "output " + k + ": MAE " + error[k] + " vs the mean's " + baseline[k]);
        }
        Exploitation partial = learner.exploit(new int[] {0, 2}, new double[] {0.4, 0.6});
        assertEquals(2, partial.outputs());
        assertEquals(0.4, partial.perception(0));
        assertEquals(0.6, partial.perception(2));
    }

    @Test
    void episode_scoresEachQueryRowByItsMeanAbsoluteError() throws IOException {
        DataTable train = table(500, 3);
        TableTask task = TableTask.of(COLUMNS, train).withQueries(table(100, 4));
        LearnerConfig config = LearnerConfig.builder().perceptions(4).errorMargin(0.1).precisionRange(0.1).build();
        Episode e = new Episode(config, task, Protocol.builder().learningCycles(500).exploitationCycles(100).build(), 5);
        EpisodeOutcome o = e.run();
        TableScore score = task.evaluate(e.learn()::predict);
        double[] mae = score.meanAbsoluteError();
        assertEquals((mae[0] + mae[1]) / 2, o.meanError(), 1e-12, "each query row once, shuffled");
        assertEquals(500, o.learner().learningCycles(), "one learner of both outputs");
    }

    @Test
    void shuffledPasses_visitEveryRowOncePerPass_fileOrderKeepsTheFile() throws IOException {
        DataTable t = table(50, 5);
        TableTask shuffled = TableTask.of(COLUMNS, t);
        VectorSource rows = shuffled.exploration(new SeededRandom(1));
        VectorSource again = shuffled.exploration(new SeededRandom(1));
        for (int pass = 0; pass < 3; pass++) {
            Set<Double> firstInputs = new HashSet<>();
            boolean inFileOrder = true;
            for (int i = 0; i < 50; i++) {
                double[] s = rows.next();
                assertArrayEquals(s, again.next(), "the same seed, the same order");
                firstInputs.add(s[0]);
                inFileOrder &= s[0] == t.value(i, t.columnIndex("x1"));
            }
            assertEquals(50, firstInputs.size(), "pass " + pass + " visits every row once");
            assertFalse(inFileOrder);
        }
        VectorSource file = shuffled.withOrder(RowOrder.FILE).exploration(new SeededRandom(1));
        for (int pass = 0; pass < 2; pass++) {
            for (int i = 0; i < 50; i++) {
                double[] s = file.next();
                assertEquals(t.value(i, t.columnIndex("x1")), s[0]);
                assertEquals(t.value(i, t.columnIndex("g")), s[5]);
            }
        }
    }

    @Test
    void samplesAreInputsThenOutputs_queriesGiveEveryInput() throws IOException {
        TableTask task = TableTask.of(COLUMNS, table(10, 6));
        double[] s = {1, 2, 3, 4, 5, 6};
        assertArrayEquals(new double[] {1, 2, 3, 4}, task.perceptions(s));
        assertArrayEquals(new double[] {5, 6}, task.outputs(s));
        assertEquals(new Query(new int[] {0, 1, 2, 3}, new double[] {1, 2, 3, 4}), task.query(s));
        assertEquals(1.5, task.error(s, new Answer(new double[] {1, 2, 3, 4}, new double[] {7, 5})));
        assertEquals(4, task.perceptions());
        assertEquals(2, task.outputs());
        assertEquals(List.of("x1", "x2", "x3", "x4"), task.perceptionNames());
        assertEquals(List.of("f", "g"), task.outputNames());
        assertTrue(task.reachable(s));
        assertFalse(task.reachable(new double[] {1, 2}));
        assertEquals("sample must hold 6 values (4 inputs, then 2 outputs), got 5",
                assertThrows(IllegalArgumentException.class, () -> task.perceptions(new double[5])).getMessage());
    }

    @Test
    void description_rebuildsTheColumns_withoutRows() throws IOException {
        TableTask task = TableTask.of(COLUMNS, table(10, 7));
        TaskDescription d = task.description();
        assertEquals("task=table, inputs=x1,x2,x3,x4, outputs=f,g, order=shuffled", d.toString());
        TableTask rebuilt = TableTask.fromDescription(d);
        assertEquals(COLUMNS, rebuilt.columns());
        assertEquals(d, rebuilt.description());
        assertTrue(rebuilt.training().isEmpty());
        assertThrows(IllegalStateException.class, () -> rebuilt.exploration(new SeededRandom(1)));
        assertThrows(IllegalStateException.class, () -> rebuilt.goals(new SeededRandom(1)));
        DataTable query = CsvTables.read(new StringReader("x4,x2,x1,x3\n4,2,1,3\n"), "query.csv");
        assertArrayEquals(new double[][] {{1, 2, 3, 4}}, rebuilt.perceptionsOf(query), "inputs read by name");
        assertEquals(RowOrder.FILE, TableTask.fromDescription(
                TaskDescription.of("task", "table", "inputs", "a", "outputs", "b", "order", "file")).order());
    }

    @Test
    void badDescriptionsAndColumns_areRefusedByName() throws IOException {
        assertEquals("task description (task=table): missing key \"outputs\"", assertThrows(
                IllegalArgumentException.class,
                () -> TableTask.fromDescription(TaskDescription.of("task", "table", "inputs", "a"))).getMessage());
        assertEquals("task description (task=table): unknown key joints; the keys of this task are task, inputs,"
                + " outputs, order", assertThrows(IllegalArgumentException.class, () -> TableTask.fromDescription(
                TaskDescription.of("task", "table", "inputs", "a", "outputs", "b", "joints", "3"))).getMessage());
        assertEquals("column \"a\" is named both as an input and as an output",
                assertThrows(InvalidTableException.class, () -> TableColumns.parse("a,b", "c,a")).getMessage());
        assertEquals("input column \"b\" is named twice",
                assertThrows(InvalidTableException.class, () -> TableColumns.parse("a,b,b", "c")).getMessage());
        assertEquals("outputs must name at least one column, got none",
                assertThrows(InvalidTableException.class, () -> TableColumns.parse("a", " ")).getMessage());
        assertEquals("inputs must not hold a blank column name, got [a, ]",
                assertThrows(InvalidTableException.class, () -> TableColumns.parse("a,", "c")).getMessage());
        DataTable t = table(5, 8);
        assertEquals("table-8.csv has no column \"h\" (an output); its columns are id, g, x4, x3, x2, x1, f",
                assertThrows(InvalidTableException.class,
                        () -> TableTask.of(TableColumns.parse("x1", "h"), t)).getMessage());
        DataTable inputsOnly = CsvTables.read(new StringReader("x1,x2,x3,x4\n1,2,3,4\n"), "q.csv");
        assertEquals("q.csv has no column \"f\" (an output); its columns are x1, x2, x3, x4",
                assertThrows(InvalidTableException.class,
                        () -> TableTask.of(COLUMNS, t).withQueries(inputsOnly)).getMessage());
    }
}
