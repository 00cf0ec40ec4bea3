package io.github.cnl.bench.tables;

import io.github.cnl.core.AnswerMode;
import io.github.cnl.core.ContextLearner;
import io.github.cnl.tasks.table.TableSettings;
import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.util.Arrays;
import java.util.Locale;

/**
 * The cost of one pooled prediction (a hand-run main, not a test): the robot table (7 inputs)
 * learnt from 3000 postures with the table settings, which gives about 3000 contexts, then rounds of
 * 1000 held-out queries answered by each rule; per query, the thread's CPU time, median over the
 * rounds after a warm-up. {@code mvn -o -q test-compile exec:java
 * -Dexec.mainClass=io.github.cnl.bench.tables.PooledBenchmark -Dexec.classpathScope=test}
 * ({@code -Dbench.rounds=7}, {@code -Dbench.warmup=3}).
 */
public final class PooledBenchmark {

    private PooledBenchmark() {
    }

    /** @param args none */
    public static void main(String[] args) {
        int rounds = Integer.getInteger("bench.rounds", 7);
        int warmup = Integer.getInteger("bench.warmup", 3);
        BenchTable table = BenchTables.of("robot7", 1);
        ContextLearner learner = TableBenchmark.learn(table, TableSettings.defaults(), 1);
        double[][] queries = table.testInputs();
        ThreadMXBean bean = ManagementFactory.getThreadMXBean();
        System.out.printf(Locale.ROOT, "robot7: %d inputs, %d contexts, %d queries per round%n", table.n(),
                learner.statistics().contextsAlive(), queries.length);
        for (AnswerMode mode : AnswerMode.values()) {
            double sink = 0;
            double[] perQuery = new double[rounds];
            for (int round = -warmup; round < rounds; round++) {
                long start = bean.getCurrentThreadCpuTime();
                for (double[] q : queries) {
                    sink += learner.exploitFull(q, mode).prediction(0);
                }
                long cpu = bean.getCurrentThreadCpuTime() - start;
                if (round >= 0) {
                    perQuery[round] = cpu / 1e3 / queries.length;
                }
            }
            Arrays.sort(perQuery);
            System.out.printf(Locale.ROOT, "%s: %.1f µs per prediction (median of %d rounds; range %.1f-%.1f) [%s]%n",
                    mode, perQuery[rounds / 2], rounds, perQuery[0], perQuery[rounds - 1], sink == 0 ? "-" : "ok");
        }
    }
}
