package io.github.cnl.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.PrintWriter;
import java.io.StringWriter;
import org.junit.jupiter.api.Test;
import picocli.CommandLine;

/** The help and the messages name each thing once, with its unit and what it takes. */
class OptionWordingTest {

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

    private static String help(String command) {
        return cnl(command, "--help").out().replaceAll("\\s+", " ");
    }

    @Test
    void run_takesOneValuePerOption_describedInTheSingular() {
        String help = help("run");
        assertTrue(help.contains("--joints=VALUE Number of joints, in [2, "), help);
        assertFalse(help.contains("Joint counts"), help);
        assertFalse(help.contains("Precision ranges"), help);
    }

    @Test
    void runsSaveModel_saysItIsADirectory() {
        String help = help("run");
        assertTrue(help.contains("--save-model=DIR A directory (unlike 'cnl learn --save-model', not a file;"), help);
    }

    @Test
    void theArmsErrorMargin_saysItsUnit_andPredictsUnit() {
        for (String command : new String[] {"run", "sweep", "compare"}) {
            String help = help(command);
            assertTrue(help.contains("in centiradians (1 = 0.01 rad; 'cnl predict' prints angles in radians)"),
                    command + ": " + help);
        }
        assertTrue(help("predict").contains("joint angles in radians"));
    }

    @Test
    void sweepsHelp_namesEverySeedAxis() {
        String help = help("sweep");
        assertTrue(help.contains("Only --joints, --arm-length and --task (when spatial) enter the seeds"), help);
    }

    @Test
    void anUnknownTask_getsTheAcceptedNames_notMalformedList() {
        Result r = cnl("run", "--task", "spherical");
        assertEquals(CnlCommand.USAGE, r.code());
        assertEquals("cnl run: --task: 'spherical' is not one of planar, spatial, urdf (see 'cnl run --help')",
                r.err().strip());
    }
}
