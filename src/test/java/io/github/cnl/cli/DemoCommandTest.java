package io.github.cnl.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.studies.EpisodeRunner;
import io.github.cnl.studies.LearningEpisode;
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
        EpisodeRunner quick = p -> LearningEpisode.run(p.toBuilder().trainingCycles(60).exploitationCycles(10)
                .build());
        StringWriter out = new StringWriter();
        CommandLine cl = CnlCommand.commandLine(quick, Optional.empty());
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
