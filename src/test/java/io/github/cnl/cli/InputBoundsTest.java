package io.github.cnl.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.experiment.Cell;
import io.github.cnl.studies.ArmAxes;
import io.github.cnl.studies.ArmStudies;
import io.github.cnl.studies.EpisodeBudget;
import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import picocli.CommandLine;

/**
 * Inputs checked before the work: values beyond what a learner takes, in a table or a goal, and
 * options beyond what the machine can hold are refused with one line naming the option or the
 * line and column, exit code 2, and nothing written.
 */
class InputBoundsTest {

    @TempDir
    Path dir;

    private record Result(int code, String out, String err) {
        String line() {
            List<String> lines = err.lines().toList();
            assertEquals(1, lines.size(), "one line on stderr: " + err);
            return lines.get(0);
        }
    }

    private static Result cnl(String... args) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        CommandLine cl = CnlCommand.commandLine();
        cl.setOut(new PrintWriter(out, true));
        cl.setErr(new PrintWriter(err, true));
        int code = cl.execute(args);
        return new Result(code, out.toString(), err.toString());
    }

    @Test
    void learn_aValueBeyondTheLearnersBound_isRefusedBeforeLearning_withItsLineAndColumn() throws IOException {
        Path data = Files.writeString(dir.resolve("big.csv"), "x,y\n0.1,0.2\n0.5,1e101\n0.7,0.3\n");
        Path model = dir.resolve("m.json");
        Result r = cnl("learn", "--data", data.toString(), "--inputs", "x", "--outputs", "y", "--save-model",
                model.toString());
        assertEquals(CnlCommand.USAGE, r.code(), r.err());
        assertTrue(r.line().contains(data + " line 3, column \"y\": 1e101 is beyond"), r.err());
        assertFalse(Files.exists(model));
    }

    @Test
    void predict_aQueryOrGoalBeyondTheLearnersBound_isRefused_andNothingWritten() throws IOException {
        Path data = Files.writeString(dir.resolve("train.csv"), "x,y\n0.1,0.2\n0.5,0.4\n0.7,0.3\n0.9,0.1\n");
        Path model = dir.resolve("m.json");
        assertEquals(0, cnl("learn", "--data", data.toString(), "--inputs", "x", "--outputs", "y", "--save-model",
                model.toString()).code());
        Path query = Files.writeString(dir.resolve("q.csv"), "x\n0.1\n1e308\n");
        Path out = dir.resolve("p.csv");
        Result r = cnl("predict", "--model", model.toString(), "--data", query.toString(), "--out", out.toString());
        assertEquals(CnlCommand.USAGE, r.code(), r.err());
        assertTrue(r.line().contains(query + " line 3, column \"x\""), r.err());
        assertFalse(Files.exists(out));
        Path models = dir.resolve("models");
        assertEquals(0, cnl("run", "--joints", "2", "--train", "20", "--exploit", "5", "--episodes", "1",
                "--save-model", models.toString(), "-q").code());
        Result goal = cnl("predict", "--model", models.resolve("model-2j-e0.json").toString(), "--goal", "1e308,0");
        assertEquals(CnlCommand.USAGE, goal.code(), goal.err());
        assertTrue(goal.line().contains("--goal 1e308,0 is beyond"), goal.err());
        assertEquals("", goal.out());
    }

    @ParameterizedTest
    @ValueSource(strings = {"--joints 1000000000|joints must be in [2, ", "--joints 100000|joints must be in [2, ",
        "--episodes 1000000000|a plan may hold", "--arm-length 1e308|arm_length must be in [",
        "--exploit 1000000000|more than the", "--train 1000000000|more than the",
        "--joints 3000 --train 1000|more than the"})
    void hugeOptions_areRefusedBeforeWork_sayingTheirBound(String option) {
        String[] parts = option.split("\\|");
        for (String command : List.of("run", "sweep")) {
            Path out = dir.resolve(command + "-out");
            java.util.Map<String, String> options = new java.util.LinkedHashMap<>(java.util.Map.of("--joints", "2",
                    "--train", "20", "--exploit", "5", "--episodes", "1"));
            String[] given = parts[0].split(" ");
            for (int i = 0; i < given.length; i += 2) {
                options.put(given[i], given[i + 1]);
            }
            StringBuilder args = new StringBuilder(command + (command.equals("sweep") ? " --out " + out : "") + " -q");
            options.forEach((k, v) -> args.append(' ').append(k).append(' ').append(v));
            Result r = cnl(args.toString().split(" "));
            assertEquals(CnlCommand.USAGE, r.code(), args + ": " + r.err());
            assertTrue(r.line().contains(parts[1]), r.err());
            assertEquals("", r.out());
            assertFalse(Files.exists(out));
        }
    }

    @Test
    void budget_refusesWhatTheHeapCannotHold_andAcceptsThePapersGrid() {
        Cell paper = ArmStudies.sweepGrid().values(ArmAxes.JOINTS, List.of(30)).build().cells().get(0);
        EpisodeBudget.check(List.of(paper), 2, 64_000_000L);
        Cell wide = ArmStudies.sweepGrid().values(ArmAxes.JOINTS, List.of(1000)).build().cells().get(0);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> EpisodeBudget.check(List.of(wide), 1, 1_000_000_000L));
        assertTrue(e.getMessage().startsWith("--joints 1000 --train 1000 --exploit 200 may need up to 4.1 GB"),
                e.getMessage());
        assertTrue(e.getMessage().contains("more than the 1.0 GB this Java may use"), e.getMessage());
    }
}
