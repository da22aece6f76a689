// handout: framework
using System.Reflection;

namespace PathTracing.Kernels;

/// <summary>One registered kernel: its name, what it does, and how to make it for a scene.</summary>
public sealed record KernelInfo(string Name, string Description, int Order, Func<Scene, IKernel> Create);

/// <summary>
/// Every kernel by name, as Nori registers its integrators: the window's number keys, the command
/// line's <c>--kernel</c>, the tests and the graders all read this one list. Kernels marked with
/// <see cref="KernelAttribute"/> in the framework are here from the start; <see cref="AddAssembly"/>
/// adds those of another assembly (the students' <c>Assignments</c>).
/// </summary>
public static class KernelRegistry
{
    private static readonly object Gate = new();
    private static readonly Dictionary<string, KernelInfo> Kernels = new(StringComparer.OrdinalIgnoreCase);
    private static readonly HashSet<Assembly> Scanned = new();

    static KernelRegistry() => AddAssembly(typeof(KernelRegistry).Assembly);

    /// <summary>The registered kernels, in their order (then by name).</summary>
    public static IReadOnlyList<KernelInfo> All
    {
        get
        {
            lock (Gate) return Kernels.Values.OrderBy(k => k.Order).ThenBy(k => k.Name, StringComparer.Ordinal).ToArray();
        }
    }

    /// <summary>The kernel a scene renders with when none is named.</summary>
    public const string DefaultName = "pathtracer";

    /// <summary>Registers a kernel under <paramref name="name"/>; a second registration of a name is an error.</summary>
    public static void Register(string name, string description, Func<Scene, IKernel> create, int order = 100)
    {
        lock (Gate)
        {
            if (Kernels.ContainsKey(name)) throw new InvalidOperationException($"a kernel named '{name}' is already registered");
            Kernels[name] = new KernelInfo(name, description, order, create);
        }
    }

    /// <summary>Registers every public class of <paramref name="assembly"/> marked with <see cref="KernelAttribute"/> and a (Scene) constructor.</summary>
    public static void AddAssembly(Assembly assembly)
    {
        lock (Gate)
        {
            if (!Scanned.Add(assembly)) return;
            foreach (Type type in assembly.GetTypes())
            {
                KernelAttribute? attribute = ReadAttribute(type);
                if (attribute is null || type.IsAbstract) continue;
                ConstructorInfo ctor = type.GetConstructor([typeof(Scene)])
                    ?? throw new InvalidOperationException($"kernel {type.Name} needs a public constructor taking a Scene");
                Register(attribute.Name, attribute.Description, scene => (IKernel)ctor.Invoke([scene]), attribute.Order);
            }
        }
    }

    /// <summary>
    /// The type's <see cref="KernelAttribute"/>, read from its metadata rather than made by
    /// <c>GetCustomAttribute</c>: on Windows under Wine, .NET 10 aborts at its first full garbage collection
    /// ("Internal CLR error", in <c>DynamicResolver.DestroyScout.Finalize</c>) once reflection has set an
    /// attribute's named property a few times, and <c>Order</c> is one (docs/WINDOW.md).
    /// </summary>
    internal static KernelAttribute? ReadAttribute(Type type)
    {
        CustomAttributeData? data = type.GetCustomAttributesData().FirstOrDefault(a => a.AttributeType == typeof(KernelAttribute));
        if (data is null) return null;
        string name = (string)data.ConstructorArguments[0].Value!, description = (string)data.ConstructorArguments[1].Value!;
        int? order = null;
        foreach (CustomAttributeNamedArgument named in data.NamedArguments)
            order = named.MemberName == nameof(KernelAttribute.Order) ? (int)named.TypedValue.Value!
                : throw new InvalidOperationException($"kernel {type.Name}: KernelAttribute has no property {named.MemberName}");
        return order is int given ? new KernelAttribute(name, description) { Order = given } : new KernelAttribute(name, description);
    }

    /// <summary>True when a kernel of that name is registered.</summary>
    public static bool Contains(string name)
    {
        lock (Gate) return Kernels.ContainsKey(name);
    }

    /// <summary>The kernel named <paramref name="name"/> (any case), or an error listing the names there are.</summary>
    public static KernelInfo Get(string name)
    {
        lock (Gate)
        {
            if (Kernels.TryGetValue(name, out KernelInfo? info)) return info;
        }
        throw new KeyNotFoundException($"unknown kernel '{name}'; known kernels: {string.Join(", ", All.Select(k => k.Name))}");
    }

    /// <summary>Makes the kernel named <paramref name="name"/> for <paramref name="scene"/>.</summary>
    public static IKernel Create(string name, Scene scene)
    {
        KernelInfo info = Get(name);
        try
        {
            return info.Create(scene);
        }
        catch (TargetInvocationException e) when (e.InnerException is not null)
        {
            throw e.InnerException;
        }
    }
}
