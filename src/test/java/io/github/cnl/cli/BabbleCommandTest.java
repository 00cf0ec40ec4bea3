package io.github.cnl.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.tasks.Episode;
import io.github.cnl.tasks.VectorSource;
import io.github.cnl.tasks.chain.ChainTask;
import io.github.cnl.tasks.chain.KinematicChain;
import io.github.cnl.tasks.chain.UrdfRobot;
import io.github.cnl.tasks.table.CsvTables;
import io.github.cnl.tasks.table.DataTable;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

class BabbleCommandTest {

    @TempDir
    Path dir;

    private record Run(int code, String out, String err) {
    }

    private static Run cnl(String... args) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        CommandLine cl = CnlCommand.commandLine();
        cl.setOut(new PrintWriter(out, true));
        cl.setErr(new PrintWriter(err, true));
        return new Run(cl.execute(args), out.toString(), err.toString());
    }

    @Test
    void aBundledRobotsPosturesAreARunsExplorationAndTheirTipsItsForwardKinematics() throws Exception {
        Path csv = dir.resolve("samples.csv");
        Run r = cnl("babble", "--task", "urdf", "--urdf", "iiwa14", "--samples", "50", "--seed", "9", "--out",
                csv.toString());
        assertEquals(0, r.code(), r.err());
        DataTable t = CsvTables.read(csv);
        ChainTask task = ChainTask.bundled("iiwa14", null);
        KinematicChain chain = task.chain();
        List<String> columns = new java.util.ArrayList<>(chain.jointNames());
        columns.addAll(List.of("x", "y", "z"));
        assertEquals(columns, t.columns());
        assertEquals(50, t.rowCount());
        VectorSource same = task.exploration(new SeededRandom(SeededRandom.derive(9, Episode.EXPLORATION_STREAM)));
        for (double[] row : t.rows()) {
            double[] q = same.next();
            assertArrayEquals(q, java.util.Arrays.copyOf(row, 7), 0);
            assertArrayEquals(chain.position(q), java.util.Arrays.copyOfRange(row, 7, 10), 0);
        }
        assertTrue(r.out().contains("50 postures of iiwa14 to iiwa_flange"), r.out());
    }

    @Test
    void givenPosturesAreCheckedAgainstTheForwardKinematics() throws Exception {
        Path in = dir.resolve("p.csv");
        KinematicChain chain = UrdfRobot.bundled("ur5e").chain();
        Files.writeString(in, String.join(",", chain.jointNames()) + "\n0,0,0,0,0,0\n0.5,-1,1,0.2,0.3,-2\n");
        Path csv = dir.resolve("out.csv");
        Run r = cnl("babble", "--urdf", "ur5e", "--postures", in.toString(), "--out", csv.toString());
        assertEquals(0, r.code(), r.err());
        DataTable t = CsvTables.read(csv);
        assertArrayEquals(new double[] {0, 0, 0, 0, 0, 0, -0.8172, -0.2329, 0.0628}, t.row(0), 1e-12);
        assertArrayEquals(chain.position(new double[] {0.5, -1, 1, 0.2, 0.3, -2}),
                java.util.Arrays.copyOfRange(t.row(1), 6, 9), 0);
    }

    @Test
    void theOutputIsNeverTheInput() throws Exception {
        Path in = dir.resolve("p.csv");
        String text = String.join(",", UrdfRobot.bundled("ur5e").chain().jointNames()) + "\n0,0,0,0,0,0\n";
        Files.writeString(in, text);
        Run r = cnl("babble", "--urdf", "ur5e", "--postures", in.toString(), "--out", in.toString());
        assertEquals(2, r.code());
        assertTrue(r.err().contains("is also --postures"), r.err());
        assertEquals(text, Files.readString(in));
    }

    @Test
    void aUrdfFileAndAPlanarArmAreBabbledToo() throws Exception {
        Path urdf = dir.resolve("robot.urdf");
        Files.writeString(urdf, UrdfRobot.bundledText("panda"));
        Path csv = dir.resolve("a.csv");
        assertEquals(0, cnl("babble", "--urdf", urdf.toString(), "--tip", "panda_link7", "--samples", "3", "--out",
                csv.toString()).code());
        assertEquals(3, CsvTables.read(csv).rowCount());
        Path planar = dir.resolve("planar.csv");
        assertEquals(0, cnl("babble", "--task", "planar", "--joints", "3", "--samples", "4", "--out",
                planar.toString()).code());
        assertEquals(List.of("theta1", "theta2", "theta3", "x", "y"), CsvTables.read(planar).columns());
    }

    @Test
    void badInputsGiveOneLineExitTwoAndWriteNothing() throws Exception {
        Path csv = dir.resolve("never.csv");
        Path doctype = dir.resolve("xxe.urdf");
        Files.writeString(doctype, "<!DOCTYPE robot [<!ENTITY e SYSTEM \"file:///etc/passwd\">]><robot name=\"&e;\"/>");
        Path floating = dir.resolve("floating.urdf");
        Files.writeString(floating, UrdfRobot.bundledText("panda").replace("name=\"panda_joint3\" type=\"revolute\"",
                "name=\"panda_joint3\" type=\"floating\""));
        Path wrongColumns = dir.resolve("cols.csv");
        Files.writeString(wrongColumns, "a,b,c,d,e,f\n0,0,0,0,0,0\n");
        Path outside = dir.resolve("outside.csv");
        Files.writeString(outside, "shoulder_pan_joint,shoulder_lift_joint,elbow_joint,wrist_1_joint,wrist_2_joint,"
                + "wrist_3_joint\n0,0,7,0,0,0\n");
        String[][] cases = {
            {"--urdf", "r2d2", "--samples", "3"},
            {"--urdf", doctype.toString(), "--samples", "3"},
            {"--urdf", floating.toString(), "--samples", "3"},
            {"--urdf", "panda", "--tip", "nowhere", "--samples", "3"},
            {"--urdf", "panda", "--samples", "0"},
            {"--urdf", "panda"},
            {"--samples", "3"},
            {"--task", "planar", "--samples", "3"},
            {"--task", "pendulum", "--joints", "3", "--samples", "3"},
            {"--urdf", "ur5e", "--postures", wrongColumns.toString()},
            {"--urdf", "ur5e", "--postures", outside.toString()},
            {"--urdf", "ur5e", "--postures", dir.resolve("missing.csv").toString()},
            {"--urdf", "ur5e", "--postures", outside.toString(), "--seed", "3"},
        };
        String[] expected = {"nor is it a bundled robot", "DOCTYPE", "panda_joint3\">: a floating joint",
            "tip link \"nowhere\"", "--samples must be in [1,", "give --samples N", "--task urdf needs --urdf",
            "--task planar needs --joints", "--task must be urdf, planar or spatial", "must have the columns",
            "elbow_joint must be within its limits", "does not exist", "--samples and --seed are for drawing"};
        for (int i = 0; i < cases.length; i++) {
            List<String> args = new java.util.ArrayList<>(List.of("babble"));
            args.addAll(List.of(cases[i]));
            args.addAll(List.of("--out", csv.toString()));
            Run r = cnl(args.toArray(new String[0]));
            assertEquals(2, r.code(), String.join(" ", cases[i]));
            assertEquals(1, r.err().strip().lines().count(), r.err());
            assertTrue(r.err().contains(expected[i]), expected[i] + " in " + r.err());
            assertFalse(r.err().contains("root:"), r.err());
            assertEquals("", r.out());
            assertFalse(Files.exists(csv));
        }
    }
}
