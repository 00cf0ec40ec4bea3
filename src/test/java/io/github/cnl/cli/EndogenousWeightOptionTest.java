package io.github.cnl.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.LearnerConfig;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import picocli.CommandLine;

/** {@code --endogenous-weight} advertises and checks the range the learner accepts, [MIN_WEIGHT, 1). */
class EndogenousWeightOptionTest {

    private static final String RANGE = "[" + LearnerConfig.MIN_WEIGHT + ", 1)";

    @TempDir
    Path dir;

    private record Result(int code, String out, String err) {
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

    @ParameterizedTest
    @ValueSource(strings = {"run", "sweep", "compare", "learn"})
    void help_saysTheLearnersRange(String command) {
        String help = cnl(command, "--help").out().replaceAll("\\s+", " ");
        int at = help.lastIndexOf("--endogenous-weight=");
        assertTrue(at >= 0, help);
        String option = help.substring(at, Math.min(help.length(), at + 120));
        assertTrue(option.contains("situations, in " + RANGE) || option.contains("situations in " + RANGE), option);
    }

    @ParameterizedTest
    @ValueSource(strings = {"run", "sweep"})
    void weightBelowTheLearnersMinimum_refusedBeforeWork_withTheRange(String command) {
        Path out = dir.resolve("out");
        String w = String.valueOf(LearnerConfig.MIN_WEIGHT / 10);
        Result r = command.equals("sweep") ? cnl("sweep", "--out", out.toString(), "--endogenous-weight", w)
                : cnl("run", "--endogenous-weight", w);
        assertEquals(CnlCommand.USAGE, r.code(), r.err());
        assertEquals(1, r.err().lines().count(), r.err());
        assertTrue(r.err().contains("endogenous_weight must be in " + RANGE + ", got " + w), r.err());
        assertFalse(Files.exists(out));
    }

    @Test
    void theLearnersMinimum_isAccepted() {
        Result r = cnl("run", "--joints", "2", "--train", "30", "--exploit", "5", "--episodes", "1",
                "--endogenous-weight", String.valueOf(LearnerConfig.MIN_WEIGHT), "--neighborhood", "4");
        assertEquals(0, r.code(), r.err());
    }
}
