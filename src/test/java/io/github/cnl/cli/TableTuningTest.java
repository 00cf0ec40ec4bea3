package io.github.cnl.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.tasks.table.DataTable;
import io.github.cnl.tasks.table.TableColumns;
import io.github.cnl.tasks.table.TableTask;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicLong;
import org.junit.jupiter.api.Test;

class TableTuningTest {

    private static TableTask task(int rows) {
        SeededRandom random = new SeededRandom(3);
        List<double[]> data = new ArrayList<>();
        for (int i = 0; i < rows; i++) {
            double a = random.nextDouble();
            double b = random.nextDouble();
            data.add(new double[] {a, b, Math.sin(3 * a) + b, a * b});
        }
        return TableTask.of(TableColumns.parse("a,b", "y,z"), DataTable.of("test", List.of("a", "b", "y", "z"), data));
    }

    @Test
    void aTrainingStillRunningWhenTheGridsShareIsSpent_stopsAtARow_keepingThePassesItFinished() {
        // A clock that advances one second each time it is read: every training sees its budget spent
        // long before it ends, so only the first one's first pass can be kept.
        AtomicLong now = new AtomicLong();
        StringWriter out = new StringWriter();
        TableTuning.Result r = TableTuning.tune(task(200), 1, 0.1, 1, 2_000_000_000L,
                () -> now.addAndGet(1_000_000_000L), new PrintWriter(out));
        assertEquals(2, r.trials().size(), "the first training's first pass, both answers: " + out);
        assertEquals(1, r.trials().get(0).settings().passes());
        assertTrue(r.trainings() < r.planned());
    }

    @Test
    void withoutABudget_everyTrainingFinishesEveryPass() {
        AtomicLong now = new AtomicLong();
        TableTuning.Result r = TableTuning.tune(task(40), 1, 0.1, 1, 0, () -> now.addAndGet(1_000_000_000L),
                new PrintWriter(new StringWriter()));
        assertEquals(r.planned(), r.trainings());
        assertEquals(r.planned() * TableTuning.PASSES.size() * 2, r.trials().size());
    }

    @Test
    void learnUnless_stopsBeforeTheRowWhereItIsAsked_andSaysSo() {
        TableTask t = task(200);
        var learner = TableTraining.newLearner(io.github.cnl.tasks.table.TableSettings.defaults().config(t, 1),
                t.outputs(), 1);
        AtomicLong asked = new AtomicLong();
        boolean all = TableTraining.learnUnless(learner, t, TableTraining.rows(t, 1), 1,
                () -> asked.incrementAndGet() > 1);
        assertFalse(all);
        assertEquals(TableTraining.STOP_EVERY, learner.learner().statistics().learningCycles());
    }
}
