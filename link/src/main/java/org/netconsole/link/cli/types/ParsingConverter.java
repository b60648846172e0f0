package org.netconsole.link.cli.types;

import picocli.CommandLine.ITypeConverter;
import picocli.CommandLine.TypeConversionException;

/**
 * A picocli converter from a parse function: the {@link IllegalArgumentException} of a bad value
 * becomes the option's one-line error ({@code Cli} prefixes the command and option names).
 */
public abstract class ParsingConverter<T> implements ITypeConverter<T> {
    /** Parses {@code text} (stripped); throws IllegalArgumentException with a message for the operator. */
    protected abstract T parse(String text);

    @Override
    public final T convert(String value) {
        try {
            return parse(value.strip());
        } catch (IllegalArgumentException e) {
            throw new TypeConversionException(e.getMessage());
        }
    }
}
