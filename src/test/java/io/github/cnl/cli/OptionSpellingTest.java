package io.github.cnl.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import picocli.CommandLine.Model.OptionSpec;
import picocli.CommandLine;

/** Options with the word "neighborhood" take both spellings, "neighborhood" and "neighbourhood". */
class OptionSpellingTest {

    @Test
    void everyNeighborhoodOption_alsoTakesTheBritishSpelling() {
        List<String> checked = new ArrayList<>();
        for (CommandLine sub : CnlCommand.commandLine().getSubcommands().values()) {
            for (OptionSpec option : sub.getCommandSpec().options()) {
                List<String> names = List.of(option.names());
                for (String name : names) {
                    if (name.contains("neighborhood")) {
                        String british = name.replace("neighborhood", "neighbourhood");
                        assertTrue(names.contains(british), sub.getCommandName() + " " + names);
                        checked.add(sub.getCommandName() + " " + name);
                    }
                }
            }
        }
        assertTrue(checked.contains("sweep --neighborhood"), checked.toString());
        assertTrue(checked.contains("sweep --neighborhood-cap"), checked.toString());
        assertTrue(checked.contains("learn --neighborhood"), checked.toString());
    }

    @ParameterizedTest
    @ValueSource(strings = {"run --neighbourhood 4", "sweep --neighbourhood 4", "sweep --neighbourhood-cap 4",
        "compare --best-neighbourhood 3=4", "learn --neighbourhood 4"})
    void theBritishSpelling_setsTheSameOption(String line) {
        String[] words = line.split(" ");
        CommandLine cl = CnlCommand.commandLine();
        List<String> args = new ArrayList<>(List.of(words));
        if (words[0].equals("learn")) {
            args.addAll(List.of("--data", "d.csv", "--inputs", "a", "--outputs", "b", "--save-model", "m.json"));
        }
        cl.parseArgs(args.toArray(String[]::new));
        OptionSpec option = cl.getSubcommands().get(words[0]).getCommandSpec()
                .findOption(words[1].replace("neighbourhood", "neighborhood"));
        Object value = option.getValue();
        assertEquals(words[2], value.toString().replaceFirst("\\.0$", ""));
    }
}
