package io.github.cnl.bench;

import io.github.cnl.cli.CnlCommand;
import io.github.cnl.core.SeededRandom;
import io.github.cnl.tasks.chain.KinematicChain;
import io.github.cnl.tasks.chain.UrdfRobot;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import picocli.CommandLine;

/**
 * Times {@code cnl learn --tune} on the forward kinematics of the KUKA iiwa 14 (7 joints → x, y, z):
 * {@code -Dtune.rows} postures (3000), uniform within ±2.5 rad per joint, seeded
 * ({@code -Dtune.seed}, 1), then the rows held out by {@code --test-fraction 0.2} are scored. Run by
 * hand: {@code mvn -o -q test-compile exec:java -Dexec.mainClass=io.github.cnl.bench.TableTuneBenchmark
 * -Dexec.classpathScope=test -Dtune.threads=1 -Dtune.seconds=60}.
 */
public final class TableTuneBenchmark {

    private TableTuneBenchmark() {
    }

    /**
     * @param args unused
     * @throws IOException if the table cannot be written
     */
    public static void main(String[] args) throws IOException {
        int rows = Integer.getInteger("tune.rows", 3000);
        long seed = Long.getLong("tune.seed", 1);
        String threads = System.getProperty("tune.threads", "1");
        String seconds = System.getProperty("tune.seconds", "60");
        KinematicChain chain = UrdfRobot.bundled("iiwa14").chain();
        SeededRandom rng = new SeededRandom(seed);
        StringBuilder b = new StringBuilder("q1,q2,q3,q4,q5,q6,q7,x,y,z\n");
        for (int r = 0; r < (int) Math.round(rows / 0.8); r++) {
            double[] q = new double[7];
            for (int j = 0; j < 7; j++) {
                q[j] = 5 * rng.nextDouble() - 2.5;
            }
            double[] p = chain.position(q);
            for (double v : q) {
                b.append(String.format(Locale.ROOT, "%.17g,", v));
            }
            b.append(String.format(Locale.ROOT, "%.17g,%.17g,%.17g%n", p[0], p[1], p[2]));
        }
        Path dir = Files.createTempDirectory("cnl-tune");
        Path data = Files.writeString(dir.resolve("iiwa.csv"), b.toString());
        CommandLine cl = CnlCommand.commandLine();
        cl.setOut(new PrintWriter(System.out, true));
        cl.setErr(new PrintWriter(System.err, true));
        long t0 = System.nanoTime();
        int code = cl.execute("learn", "--data", data.toString(), "--inputs", "q1,q2,q3,q4,q5,q6,q7", "--outputs",
                "x,y,z", "--save-model", dir.resolve("m.json").toString(), "--tune", "--tune-seconds", seconds,
                "--threads", threads, "--test-fraction", "0.2", "--seed", Long.toString(seed));
        System.out.printf(Locale.ROOT, "exit %d, %.1f s in all%n", code, (System.nanoTime() - t0) / 1e9);
    }
}
