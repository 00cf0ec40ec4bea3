package io.github.cnl.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.studies.AnswerMethods;
import io.github.cnl.studies.ArmAxes;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Path;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/** The demo says what its error column is a percentage of. */
class DemoCommandTest {

    @TempDir
    Path dir;

    @Test
    void demo_explainsItsErrorColumn_underTheTable() {
        // the demo's grid with short episodes, so that the test stays fast
        AnswerMethods quick = PaperStandIn.registry((cell, seed) -> AnswerMethods.PAPER_EXPLOITATION.run(
                cell.with(ArmAxes.TRAIN, 60).with(ArmAxes.EXPLOIT, 10), seed));
        StringWriter out = new StringWriter();
        CommandLine cl = CnlCommand.commandLine(Optional.empty(), quick);
        cl.setOut(new PrintWriter(out, true));
        cl.setErr(new PrintWriter(new StringWriter(), true));
        assertEquals(0, cl.execute("demo", "--out", dir.resolve("demo").toString()));
        String text = out.toString();
        int table = text.indexOf("error %");
        int note = text.indexOf(DemoCommand.ERROR_NOTE);
        assertTrue(table >= 0 && note > table, text);
        assertTrue(DemoCommand.ERROR_NOTE.contains("% of the reach diameter 2L"), DemoCommand.ERROR_NOTE);
    }

    @Test
    void help_saysWhatTheErrorIsAPercentageOf() {
        StringWriter out = new StringWriter();
        CommandLine cl = CnlCommand.commandLine();
        cl.setOut(new PrintWriter(out, true));
        assertEquals(0, cl.execute("demo", "--help"));
        assertTrue(out.toString().replaceAll("\\s+", " ").contains("% of the reach diameter 2L"), out.toString());
    }
}
