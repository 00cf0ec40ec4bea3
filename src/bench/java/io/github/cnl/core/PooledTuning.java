package io.github.cnl.core;

import io.github.cnl.bench.tables.BenchTable;
import io.github.cnl.bench.tables.BenchTables;
import io.github.cnl.bench.tables.Score;
import io.github.cnl.bench.tables.TableBenchmark;
import io.github.cnl.tasks.table.TableSettings;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;

/**
 * How the pooled answer's own settings were chosen (a hand-run main, not a test): on the benchmark
 * tables learnt with the table settings, the held-out score of the pooled answer for each setting
 * of {@link PooledAnswer.Settings} in a grid (the default first): the contexts pooled as multiples of
 * n + 1 ({@code -Dtune.k=2,3,4}), the bandwidth ({@code -Dtune.h=0.5,0.75,1}), the ridge
 * ({@code -Dtune.ridge=0.001,0.01}) and the confidence's power ({@code -Dtune.confidence=0.5}), and a
 * blend of the k nearest contexts' own models at the query ({@code -Dtune.blend=4,8,16}).
 * {@code mvn -o -q test-compile exec:java -Dexec.mainClass=io.github.cnl.core.PooledTuning
 * -Dexec.classpathScope=test -Dtables.seeds=11,12} (seeds no committed table uses).
 */
public final class PooledTuning {

    private PooledTuning() {
    }

    private static double[] doubles(String key, String fallback) {
        String v = System.getProperty(key, fallback);
        return v.isEmpty() ? new double[0] : Arrays.stream(v.split(",")).mapToDouble(Double::parseDouble).toArray();
    }

    /** @param args none */
    public static void main(String[] args) {
        long[] seeds = Arrays.stream(System.getProperty("tables.seeds", "11").split(",")).mapToLong(Long::parseLong)
                .toArray();
        List<String> names = List.of(System.getProperty("tables.names", String.join(",", BenchTables.names()))
                .split(","));
        System.out.println("table,variant,contexts,bandwidth,ridge,confidencePower,blend,score");
        for (String name : names) {
            for (long seed : seeds) {
                BenchTable table = BenchTables.of(name, seed);
                ContextLearner learner = TableBenchmark.learn(table, TableSettings.defaults(), seed);
                int n = table.n();
                PooledAnswer.Settings d = PooledAnswer.Settings.defaults(n);
                List<PooledAnswer.Settings> variants = new ArrayList<>();
                variants.add(d);
                for (double k : doubles("tune.k", "2,3,4")) {
                    for (double h : doubles("tune.h", "0.5,0.75,1")) {
                        for (double r : doubles("tune.ridge", "0.001,0.01")) {
                            for (double g : doubles("tune.confidence", "0.5")) {
                                variants.add(new PooledAnswer.Settings((int) Math.round(k * (n + 1)), h, r, g,
                                        false));
                            }
                        }
                    }
                }
                for (double k : doubles("tune.blend", "")) {
                    variants.add(new PooledAnswer.Settings((int) k, 0.5, 0, d.confidencePower(), true));
                }
                for (int v = 0; v < variants.size(); v++) {
                    PooledAnswer.Settings s = variants.get(v);
                    PooledAnswer pooled = new PooledAnswer(learner, n, table.m(), s);
                    double[][] q = table.testInputs();
                    double[][] p = new double[q.length][];
                    for (int r = 0; r < q.length; r++) {
                        p[r] = pooled.answer(q[r], true).predictions();
                    }
                    System.out.printf(Locale.ROOT, "%s,%d,%d,%s,%s,%s,%s,%.4f%n", name, v, s.contexts(), s.bandwidth(),
                            s.ridge(), s.confidencePower(), s.blend(), Score.worst(table, p));
                }
            }
        }
    }
}
