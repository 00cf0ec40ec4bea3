package io.github.cnl.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.studies.AnswerMethods;
import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/** A method of the tests' own ({@link StoredPostureAtRandom}) runs through {@code compare} by one registration. */
class ToyAnswerMethodTest {

    private static final AnswerMethods METHODS = AnswerMethods.builtIn().toBuilder()
            .register(new StoredPostureAtRandom()).build();

    private final StringWriter out = new StringWriter();
    private final StringWriter err = new StringWriter();

    private int compare(AnswerMethods methods, String... args) {
        CommandLine cli = CnlCommand.commandLine(Optional.empty(), methods);
        cli.setOut(new PrintWriter(out, true));
        cli.setErr(new PrintWriter(err, true));
        String[] all = new String[args.length + 1];
        all[0] = "compare";
        System.arraycopy(args, 0, all, 1, args.length);
        return cli.execute(all);
    }

    /** {@return the mean of the mean_error column over the rows of a method} */
    private static double meanError(List<String> lines, String method) {
        List<String> header = List.of(lines.get(0).split(","));
        int m = header.indexOf("method");
        int e = header.indexOf("mean_error");
        return lines.stream().skip(1).map(l -> l.split(",")).filter(f -> f[m].equals(method))
                .mapToDouble(f -> Double.parseDouble(f[e])).average().orElseThrow();
    }

    @Test
    void theToyMethod_runsThroughCompare_onThePlanarAndTheSpatialArm_andResumes(@TempDir Path dir) throws IOException {
        for (String task : List.of("planar", "spatial")) {
            Path target = dir.resolve(task);
            String[] args = {"--task", task, "--joints", "3", "--methods", StoredPostureAtRandom.NAME
                + ",nearest-neighbour", "--episodes", "2", "--train", "200", "--exploit", "20", "--threads", "1", "-q",
                "--out", target.toString()};
            assertEquals(0, compare(METHODS, args), err.toString());
            List<String> lines = Files.readAllLines(target.resolve("compare.csv"));
            assertEquals(1 + 2 * 2, lines.size(), String.join("\n", lines));
            double random = meanError(lines, StoredPostureAtRandom.NAME);
            double nearest = meanError(lines, "nearest-neighbour");
            assertTrue(random > 2 * nearest, task + ": a posture at random " + random + " vs the nearest " + nearest);
            assertEquals(0, compare(METHODS, args), err.toString());
            assertEquals(lines, Files.readAllLines(target.resolve("compare.csv")), "a complete comparison runs nothing");
        }
    }

    @Test
    void theHelpListsTheToyMethod_andTheBuiltInCommandLineRefusesIt(@TempDir Path dir) {
        assertEquals(0, compare(METHODS, "--help"));
        assertTrue(out.toString().contains(StoredPostureAtRandom.NAME), out.toString());
        assertEquals(2, compare(AnswerMethods.builtIn(), "--methods", StoredPostureAtRandom.NAME, "--out",
                dir.resolve("x").toString()));
        assertTrue(err.toString().contains("method must be one of nearest-neighbour,"), err.toString());
        assertTrue(err.toString().contains("got '" + StoredPostureAtRandom.NAME + "'"), err.toString());
    }

    @Test
    void aNameIsRegisteredOnce() {
        IllegalArgumentException e = org.junit.jupiter.api.Assertions.assertThrows(IllegalArgumentException.class,
                () -> METHODS.toBuilder().register(new StoredPostureAtRandom()));
        assertEquals("method name '" + StoredPostureAtRandom.NAME + "' is registered already", e.getMessage());
    }
}
