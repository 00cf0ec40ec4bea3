package io.github.cnl.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.experiment.PlannedEpisode;
import io.github.cnl.experiment.ShardSpec;
import io.github.cnl.experiment.TinySweeps;
import io.github.cnl.studies.ArmStudies;
import io.github.cnl.studies.EpisodeParameters;
import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/** The sweep presets of {@code experiments/presets} parse, and the paper's preset is the grid {@code reproduce} runs. */
class PresetsTest {

    private static final Path PRESETS = Path.of("experiments", "presets");

    @Test
    void everyPreset_parsesAsACommandOfTheRunner() throws IOException {
        List<Path> presets;
        try (Stream<Path> files = Files.list(PRESETS)) {
            presets = files.filter(f -> f.toString().endsWith(".args")).sorted().toList();
        }
        assertFalse(presets.isEmpty());
        for (Path preset : presets) {
            CommandLine.ParseResult parsed = CnlCommand.commandLine().parseArgs("@" + preset);
            assertTrue(parsed.hasSubcommand(), preset + " names a subcommand");
        }
    }

    @Test
    void paperPreset_plansExactlyTheEpisodesOfReproduce(@TempDir Path dir) {
        Set<EpisodeParameters> planned = new HashSet<>();
        CommandLine cl = CnlCommand.commandLine(Optional.empty(), PaperStandIn.registry((cell, seed) -> {
            synchronized (planned) {
                planned.add(ArmStudies.parameters(cell, seed));
            }
            return TinySweeps.measures(0);
        }));
        cl.setOut(new PrintWriter(new StringWriter()));
        StringWriter err = new StringWriter();
        cl.setErr(new PrintWriter(err));
        int code = cl.execute("@" + PRESETS.resolve("paper.args"), "--out", dir.toString(), "--quiet");
        assertEquals(0, code, err.toString());
        List<EpisodeParameters> expected = new ArrayList<>();
        for (PlannedEpisode e : ArmStudies.paperPlan(ShardSpec.WHOLE).episodes()) {
            expected.add(ArmStudies.parameters(e.cell(), e.seed()));
        }
        assertEquals(1620, expected.size());
        assertEquals(new HashSet<>(expected), planned);
    }

    @Test
    void baselinesReadme_quotesThePresetsValues() throws IOException {
        String preset = Files.readString(PRESETS.resolve("baselines.args"));
        String readme = Files.readString(Path.of("experiments", "baselines", "README.md"));
        for (String line : preset.lines().filter(l -> l.startsWith("--")).toList()) {
            assertTrue(readme.contains(line), "experiments/baselines/README.md quotes '" + line + "' of the preset");
        }
    }
}
