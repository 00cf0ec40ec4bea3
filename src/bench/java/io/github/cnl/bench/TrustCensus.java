package io.github.cnl.bench;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;

/**
 * A plain harness (not a test) that counts how well the project holds against misuse and faults:
 * (1) an enumerated catalogue of bad calls on the public API and the command line, each refused with
 * a message naming the argument and no change of the learner ({@link BadInputCensus}); (2) a saved
 * learner file damaged by bit flips, digit changes, truncations and line deletions
 * ({@link FileDamageCensus}); (3) the packaged command line killed with SIGKILL during a sweep and a
 * comparison and resumed until done, then compared with an unkilled run ({@link KilledSweepCensus});
 * (4) a soak of 100 000 situations on smooth and on contradictory data ({@link SoakCensus}).
 *
 * <p>Run with {@code mvn -o -q -B package -DskipTests} (for section 3's jar), then
 * {@code mvn -o -q -B test-compile exec:java -Dexec.mainClass=io.github.cnl.bench.TrustCensus
 * -Dexec.classpathScope=test -Dexec.args="..."}. Arguments: the sections to run among {@code bad},
 * {@code damage}, {@code kill}, {@code soak} (all by default), and {@code --seed S} (1),
 * {@code --kills N} (20 kills of the sweep; the comparison gets a quarter), {@code --sample N}
 * (20 000 damaged files of a kind at most), {@code --soak N} (100 000 cycles), {@code --jar FILE}
 * ({@code target/cnl-cli.jar}), {@code --list} (every bad call with what it threw). Every finding is printed on a line starting with {@code FINDING}.
 */
public final class TrustCensus {

    private TrustCensus() {
    }

    /**
     * @param args see the class comment
     * @throws Exception if a section cannot run at all
     */
    public static void main(String[] args) throws Exception {
        Set<String> sections = new LinkedHashSet<>();
        long seed = 1;
        boolean list = false;
        int kills = 20;
        int sample = 20_000;
        long soak = 100_000;
        Path jar = Path.of("target", "cnl-cli.jar");
        for (int i = 0; i < args.length; i++) {
            switch (args[i]) {
                case "--seed" -> seed = Long.parseLong(args[++i]);
                case "--kills" -> kills = Integer.parseInt(args[++i]);
                case "--sample" -> sample = Integer.parseInt(args[++i]);
                case "--soak" -> soak = Long.parseLong(args[++i]);
                case "--jar" -> jar = Path.of(args[++i]);
                case "--list" -> list = true;
                case "bad", "damage", "kill", "soak" -> sections.add(args[i]);
                default -> throw new IllegalArgumentException("unknown argument '" + args[i]
                        + "': expected bad, damage, kill, soak, --seed S, --kills N, --sample N, --soak N, --jar FILE, --list");
            }
        }
        if (sections.isEmpty()) {
            sections.addAll(List.of("bad", "damage", "kill", "soak"));
        }
        Path dir = Files.createTempDirectory("cnl-census");
        try {
            System.out.println("cnl trust census, seed " + seed);
            if (sections.contains("bad")) {
                System.out.println("1. bad inputs (learner of 3 perceptions after 200 situations)");
                BadInputCensus.Report report = new BadInputCensus(dir).run(seed);
                if (list) {
                    BadInputCensus.list(report, System.out::println);
                }
                BadInputCensus.print(report, System.out::println);
            }
            if (sections.contains("damage")) {
                System.out.println("2. file damage (at most " + sample + " damaged files of a kind, seeded)");
                FileDamageCensus census = new FileDamageCensus(dir, sample);
                census.print(census.run(seed), System.out::println);
            }
            if (sections.contains("kill")) {
                System.out.println("3. killed runs (SIGKILL at seeded times, resumed until complete)");
                if (!Files.isRegularFile(jar)) {
                    throw new IllegalStateException(jar + " does not exist: build it with mvn -o -q -B package -DskipTests");
                }
                KilledSweepCensus census = new KilledSweepCensus(jar, dir);
                List<KilledSweepCensus.Result> results = new ArrayList<>();
                results.add(census.run("sweep", List.of("sweep", "--joints", "2,3", "--neighborhood", "0,4",
                        "--episodes", "10", "--exploit", "50", "--threads", "2", "--seed", Long.toString(seed), "-q"),
                        "episodes.csv", kills, seed));
                results.add(census.run("compare", List.of("compare", "--joints", "2,3", "--train", "1000", "--exploit",
                        "50", "--episodes", "3", "--threads", "2", "--seed", Long.toString(seed), "-q"),
                        "compare.csv", Math.max(1, kills / 4), seed + 1));
                KilledSweepCensus.print(results, System.out::println);
            }
            if (sections.contains("soak")) {
                System.out.println("4. soak (3 perceptions, k_N 8, epsilon 0.05, " + soak + " cycles)");
                SoakCensus.print(List.of(SoakCensus.smooth(soak, seed), SoakCensus.contradictory(soak, seed),
                        SoakCensus.contradictoryPoints(soak, seed)),
                        System.out::println);
            }
        } finally {
            BadInputCensus.deleteTree(dir);
        }
    }
}
