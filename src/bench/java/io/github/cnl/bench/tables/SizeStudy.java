package io.github.cnl.bench.tables;

import io.github.cnl.core.AnswerMode;
import io.github.cnl.core.ContextLearner;
import io.github.cnl.persist.LearnerFile;
import io.github.cnl.tasks.table.TableSettings;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;

/**
 * Contexts and learner-file size against rows (a hand-run main, not a test): a benchmark table of
 * 10^3, 10^4 and 10^5 rows learnt with the table settings, the contexts alive, the size of the saved
 * learner, the learning time and the held-out score of the pooled answer.
 * {@code mvn -o -q test-compile exec:java -Dexec.mainClass=io.github.cnl.bench.tables.SizeStudy
 * -Dexec.classpathScope=test -Dsize.names=smooth,robot7 -Dsize.rows=1000,10000,100000 -Dsize.rho=0.05}.
 */
public final class SizeStudy {

    private SizeStudy() {
    }

    /**
     * @param args none
     * @throws IOException if the temporary file cannot be written
     */
    public static void main(String[] args) throws IOException {
        List<String> names = List.of(System.getProperty("size.names", "smooth,robot7").split(","));
        int[] rows = Arrays.stream(System.getProperty("size.rows", "1000,10000,100000").split(","))
                .mapToInt(Integer::parseInt).toArray();
        double[] rhos = Arrays.stream(System.getProperty("size.rho", String.valueOf(TableSettings.DEFAULT_PRECISION_RANGE))
                .split(",")).mapToDouble(Double::parseDouble).toArray();
        Path file = Files.createTempFile("cnl-size", ".json");
        System.out.println("| table | ρ | rows | contexts | contexts / row | file (MB) | learning (s) | pooled score |");
        System.out.println("|---|---|---|---|---|---|---|---|");
        try {
            for (String name : names) {
                for (double rho : rhos) {
                    for (int r : rows) {
                        BenchTable table = BenchTables.of(name, 1, r);
                        long start = System.nanoTime();
                        ContextLearner learner = TableBenchmark.learn(table, TableSettings.defaults()
                                .withPrecisionRange(rho), 1);
                        double seconds = (System.nanoTime() - start) / 1e9;
                        LearnerFile.write(learner.exportState(), file);
                        int contexts = learner.statistics().contextsAlive();
                        System.out.printf(Locale.ROOT, "| %s | %s | %d | %d | %.2f | %.1f | %.1f | %.3f |%n", name, rho, r,
                                contexts, (double) contexts / r, Files.size(file) / 1e6, seconds,
                                TableBenchmark.score(learner, table, AnswerMode.POOLED));
                    }
                }
            }
        } finally {
            Files.deleteIfExists(file);
        }
    }
}
